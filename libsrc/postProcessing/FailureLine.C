#include "postProcessing/FailureLine.H"

#include "core/FatalError.H"
#include "particles/ParticleType.H"
#include "postProcessing/GrainClusters.H"
#include "postProcessing/Polyline.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace gsph
{

namespace
{

//- The highest bottom above the bed, in spacings, of a static particle that touches the bed.
constexpr scalar maxBaseLiftSpacings = 1;

//- What a material particle is to the failure line.
enum class Kind
{
    //- Not static.
    moving,
    //- Static and connected to the bed through static particles.
    base,
    //- Static, not connected to the bed.
    loose
};

//- One material particle of a bin: its height and kind.
struct Grain
{
    //- Centre height y.
    scalar y;
    //- What it is to the line.
    Kind kind;
};

//- Which of the static points are connected to the bed: those touching it and those connected to them.
std::vector<bool> bedConnected(const std::vector<Vector>& points, scalar spacing, scalar bed)
{
    const scalar maxBottom = bed + maxBaseLiftSpacings*spacing*(1 + 1e-9);
    std::vector<int> touching;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        if (points[i][dim - 1] - 0.5*spacing <= maxBottom)
        {
            touching.push_back(static_cast<int>(i));
        }
    }
    return GrainClusters(points, spacing).connectedTo(touching);
}

//- The top of the static base of a bin's grains (sorted up), above the bed; none if it has no base.
std::optional<scalar> baseTop(const std::vector<Grain>& grains, scalar spacing, scalar bed)
{
    if (grains.empty() || grains.front().kind != Kind::base)
    {
        return std::nullopt;
    }
    scalar top = grains.front().y;
    for (std::size_t k = 1; k < grains.size(); ++k)
    {
        if (grains[k].kind == Kind::base)
        {
            top = grains[k].y;
            continue;
        }
        // A lone moving grain with a base grain next above it is in the base.
        const bool lone =
            grains[k].kind == Kind::moving && k + 1 < grains.size() && grains[k + 1].kind == Kind::base;
        if (!lone)
        {
            break;
        }
    }
    return top + 0.5*spacing - bed;
}

} // namespace


FailureLine::FailureLine(std::vector<Segment> segments)
:
    segments_(std::move(segments))
{}


FailureLine FailureLine::extract
(
    const std::vector<Vector>& position,
    const std::vector<int>& type,
    const std::vector<int>& isStatic,
    scalar spacing,
    const Vector& origin,
    scalar binWidth
)
{
    if (position.size() != type.size() || position.size() != isStatic.size())
    {
        throw FatalError
        (
            "position has " + std::to_string(position.size()) + " values, type "
          + std::to_string(type.size()) + " and static " + std::to_string(isStatic.size()),
            "FailureLine::extract"
        );
    }
    if (!(spacing > 0) || !(binWidth > 0))
    {
        throw FatalError("spacing and bin width must be positive", "FailureLine::extract");
    }
    const scalar x0 = origin[0];
    const scalar bed = origin[dim - 1];

    // The material grains of each bin, bins in order along x.
    std::vector<std::size_t> material;
    std::vector<Vector> still;
    for (std::size_t i = 0; i < position.size(); ++i)
    {
        if (type[i] == ParticleType::material && position[i].allFinite() && position[i][0] >= x0)
        {
            material.push_back(i);
            if (isStatic[i] == 1)
            {
                still.push_back(position[i]);
            }
        }
    }
    const std::vector<bool> connected = bedConnected(still, spacing, bed);
    std::map<long, std::vector<Grain>> bins;
    std::size_t k = 0;
    for (const std::size_t i : material)
    {
        const long bin = static_cast<long>(std::floor((position[i][0] - x0)/binWidth));
        Kind kind = Kind::moving;
        if (isStatic[i] == 1)
        {
            kind = connected[k++] ? Kind::base : Kind::loose;
        }
        bins[bin].push_back({position[i][dim - 1], kind});
    }

    // Empty bins no wider together than the largest connecting gap do not break a segment.
    const long maxEmptyBins =
        static_cast<long>(std::floor(GrainClusters::maxGapSpacings*spacing/binWidth*(1 + 1e-9)));
    std::vector<Segment> segments;
    long previous = 0;
    bool open = false;
    for (auto& [bin, grains] : bins)
    {
        std::sort
        (
            grains.begin(), grains.end(),
            [](const Grain& a, const Grain& b) { return a.y < b.y; }
        );
        const std::optional<scalar> top = baseTop(grains, spacing, bed);
        if (open && (!top || bin - previous - 1 > maxEmptyBins))
        {
            segments.back().x.push_back(x0 + static_cast<scalar>(previous + 1)*binWidth);
            segments.back().h.push_back(0);
            open = false;
        }
        if (!top)
        {
            continue;
        }
        if (!open)
        {
            segments.emplace_back();
            segments.back().x.push_back(x0 + static_cast<scalar>(bin)*binWidth);
            segments.back().h.push_back(bin == 0 ? *top : 0);
            open = true;
        }
        segments.back().x.push_back(x0 + (static_cast<scalar>(bin) + 0.5)*binWidth);
        segments.back().h.push_back(*top);
        previous = bin;
    }
    if (open)
    {
        segments.back().x.push_back(x0 + static_cast<scalar>(previous + 1)*binWidth);
        segments.back().h.push_back(0);
    }
    return FailureLine(std::move(segments));
}


std::optional<scalar> FailureLine::at(scalar x) const
{
    for (const Segment& segment : segments_)
    {
        if (x < segment.x.front() || x > segment.x.back())
        {
            continue;
        }
        return Polyline::interpolate(segment.x, segment.h, x);
    }
    return std::nullopt;
}


std::optional<scalar> FailureLine::angle(scalar lower, scalar upper) const
{
    // Only a segment that starts at the back wall starts above the bed.
    if (segments_.empty() || segments_.front().h.front() <= 0)
    {
        return std::nullopt;
    }
    const Segment& wedge = segments_.front();
    const scalar top = wedge.h.front();
    scalar n = 0, sx = 0, sh = 0, sxx = 0, sxh = 0;
    for (std::size_t i = 0; i < wedge.x.size(); ++i)
    {
        if (wedge.h[i] < lower*top || wedge.h[i] > upper*top) continue;
        n += 1;
        sx += wedge.x[i];
        sh += wedge.h[i];
        sxx += wedge.x[i]*wedge.x[i];
        sxh += wedge.x[i]*wedge.h[i];
    }
    const scalar spread = n*sxx - sx*sx;
    if (n < 3 || !(spread > 0)) return std::nullopt;
    const scalar slope = (n*sxh - sx*sh)/spread;
    return std::atan(-slope)*180/std::acos(scalar(-1));
}


std::string FailureLine::text(const std::string& header) const
{
    std::ostringstream out;
    Polyline::writeHeader(out, header);
    for (std::size_t k = 0; k < segments_.size(); ++k)
    {
        if (k > 0)
        {
            out << "\n";
        }
        for (std::size_t i = 0; i < segments_[k].x.size(); ++i)
        {
            out << segments_[k].x[i] << " " << segments_[k].h[i] << "\n";
        }
    }
    return out.str();
}

} // namespace gsph
