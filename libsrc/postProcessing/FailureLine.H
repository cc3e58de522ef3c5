#pragma once
// The failure line of a collapsing column: the boundary between the static
// material (field 'static' = 1: slower than the solver's staticSpeed) resting
// on the bed and the material moving over it or beside it.
//
// The static base is the set of static particles connected to the bed: those
// touching it (bottom y - s/2 at most one spacing s above the bed y0) and
// those joined to them through static particles with gaps (centre distance
// less s) of at most 2 s, as the surface's connectivity (SurfaceProfile). So a
// static grain carried in the flow, or the slow top of a falling column, is
// not part of the base, while a hole in the base is bridged as in the surface.
//
// The x axis is cut into bins of width w from the back wall x0 towards +x, as
// for SurfaceProfile. In each bin the material particles are taken from the
// bed up: the bin has a static base if its lowest particle is in the base. It
// goes on up through the particles of the base and ends below the first other
// particle, moving or not; its height is the top (y + s/2 - y0) of its
// highest particle. A lone moving particle inside the base (the particle next
// above it in the base) does not end it: speeds scatter about the static
// threshold there.
//
// A run of bins with a static base is one segment of the line, bridging empty
// bins no wider together than 2 s (a bin with material but no base ends it):
// the polyline from (x0, h of bin 0) if the run starts at the back wall, from
// the bed at the left edge of its first bin otherwise, through the centre of
// each bin at its height, down to the bed at the right edge of its last bin.
// Once the whole deposit is at rest the line is its surface (SurfaceProfile),
// but for the last half bin, where it goes down to the bed at the front.
//
// Resolution: one spacing, as the surface: the top of a bin's highest static
// particle stands for the line in that bin.

#include "core/Dimension.H"

#include <optional>
#include <string>
#include <vector>

namespace gsph
{

//- The boundary between static and moving material as polyline segments h(x) above the bed.
class FailureLine
{
public:
    //- One segment: stations x (strictly increasing) and heights h above the bed.
    struct Segment
    {
        //- Stations x.
        std::vector<scalar> x;
        //- Heights above the bed at the stations.
        std::vector<scalar> h;
    };

    //- Extract the line from the material particles (type 0) with their static flags (1 static, 0 moving), of spacing s, from origin (back wall x, bed y) in bins of width binWidth.
    static FailureLine extract
    (
        const std::vector<Vector>& position,
        const std::vector<int>& type,
        const std::vector<int>& isStatic,
        scalar spacing,
        const Vector& origin,
        scalar binWidth
    );

    //- The segments in order along x.
    const std::vector<Segment>& segments() const { return segments_; }

    //- The height at x, linear within a segment; none where no segment covers x.
    std::optional<scalar> at(scalar x) const;

    //- The angle of the failure surface in degrees from the horizontal: the
    //- least-squares slope of the segment that starts at the back wall, over
    //- its stations between the fractions lower and upper of its height there
    //- (the wedge's flank, without its top and toe); none without such a
    //- segment or with fewer than three such stations.
    std::optional<scalar> angle(scalar lower = 0.2, scalar upper = 0.8) const;

    //- The line as "x h" lines under the '#' comment lines of header, a blank line between segments.
    std::string text(const std::string& header) const;

private:
    //- A line of the given segments.
    explicit FailureLine(std::vector<Segment> segments);

    //- The segments in order along x.
    std::vector<Segment> segments_;
};

} // namespace gsph
