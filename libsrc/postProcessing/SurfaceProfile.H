#pragma once
// The free-surface height h(x) of a granular deposit, sampled from the
// material particles or read from a two-column file of measured heights.
//
// Sampling. The deposit is the largest connected set of material particles
// at or beyond the back wall x0, two particles being connected when the gap
// between them (centre distance less one spacing s) is at most 2 s. So
// splashed grains, and clusters of them, more than 2 s from the deposit are not
// surface. Connecting through the whole neighbourhood, not only straight down a
// column, matters in the flowing column: a bin one spacing wide often holds a
// vertical hole of several spacings while the material on both sides bridges it.
// The x axis is cut into bins of width w (by default s) from x0 towards the
// front (+x); h of a bin is the highest top (y + s/2 - y0, y0 the bed) of the
// deposit's particles in it. The front L is the right edge of the last
// non-empty bin, the height at the back wall H is h of the first bin (0 if it
// is empty).
//
// The profile is the polyline through (x0, H), the centre of every non-empty
// bin with its h, and (L, h of the last bin), so level over the outer halves
// of the end bins of a deposit against the wall. Empty bins inside the deposit
// are bridged. It is read as linear between its stations, equal to the first
// height before the first station and zero beyond the last one (the front).
//
// Resolution: one spacing. A particle's top stands for the surface of its
// bin, so h is known to within s (to s/2 on a lattice at rest) and L to within
// one bin width. Bins finer than s are often empty, coarser ones smooth the
// surface.

#include "core/Dimension.H"

#include <filesystem>
#include <string>
#include <vector>

namespace gsph
{

//- The surface height of a deposit as a polyline h(x) with its front and back-wall height.
class SurfaceProfile
{
public:
    //- A profile through the given stations (strictly increasing) and heights.
    SurfaceProfile(std::vector<scalar> stations, std::vector<scalar> heights);

    //- Sample the material particles (type 0) of spacing s from origin (back wall x, bed y) in bins of width binWidth.
    static SurfaceProfile sample
    (
        const std::vector<Vector>& position,
        const std::vector<int>& type,
        scalar spacing,
        const Vector& origin,
        scalar binWidth
    );

    //- Read a two-column file "x h" ('#' starts a comment); error naming the file and line, and
    //- naming the file if its last station is not the end of the profile a header line of
    //- surfaceSample's gives (a file cut short).
    static SurfaceProfile readFile(const std::filesystem::path& file);
    //- Read the rest of a two-column text "x h" of file from in, linesRead lines of it already read; errors as readFile's.
    static SurfaceProfile read(std::istream& in, const std::filesystem::path& file, int linesRead = 0);

    //- The profile as "x h" lines under the '#' comment lines of header.
    std::string text(const std::string& header) const;

    //- The stations x.
    const std::vector<scalar>& stations() const { return stations_; }

    //- The heights h at the stations.
    const std::vector<scalar>& heights() const { return heights_; }

    //- The front L: the last station.
    scalar front() const { return stations_.back(); }

    //- The front of the deposit where it is at least thickness thick: the farthest
    //- point of the profile at height thickness (linear between stations), the last
    //- station if its height is thickness or more, the first station if no height is.
    scalar frontAt(scalar thickness) const;

    //- The height at the back wall H: the first height.
    scalar backHeight() const { return heights_.front(); }

    //- The height at x: linear between stations, the first height before them, zero beyond the front.
    scalar at(scalar x) const;

    //- The heights at each of the stations xs.
    std::vector<scalar> at(const std::vector<scalar>& xs) const;

private:
    //- Stations, strictly increasing.
    std::vector<scalar> stations_;
    //- Heights at the stations.
    std::vector<scalar> heights_;
};

} // namespace gsph
