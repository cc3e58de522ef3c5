#include "parallel/Decomposition.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "parallel/Communicator.H"
#include "parallel/DecompositionMethod.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace gsph
{

namespace
{
//- Bisection steps of a weighted median (the cut to within 2^-60 of the extent).
constexpr int medianIterations = 60;
//- Values per node in the written tree.
constexpr int nodeWidth = 5;
}

Decomposition::Decomposition()
:
    nodes_(1)
{}

Decomposition Decomposition::build
(
    const DecompositionMethod& method,
    int parts,
    const std::vector<Vector>& x,
    const std::vector<double>& weight,
    size_t n,
    const Communicator& comm
)
{
    const auto weightOf = [&](size_t i) { return weight.empty() ? 1.0 : weight[i]; };
    if (parts < 1) throw FatalError("numberOfSubdomains must be at least 1, found " + std::to_string(parts));
    Decomposition result;
    result.parts_ = parts;
    // The open regions: node index, first rank, number of ranks.
    struct Region
    {
        //- Index of the region's node in the cut tree.
        int node;
        //- The first rank the region is shared among.
        int firstRank;
        //- Number of ranks it is shared among.
        int ranks;
    };
    std::vector<Region> open{{0, 0, parts}};
    std::vector<int> where(n, 0);
    Vector rootLo = Vector::Zero();
    Vector rootHi = Vector::Zero();
    constexpr scalar huge = std::numeric_limits<scalar>::max();
    bool root = true;
    while (!open.empty())
    {
        // Regions of one rank are leaves; the others are cut, all of a level together.
        std::vector<Region> cutting;
        for (const Region& r : open)
        {
            if (r.ranks == 1) result.nodes_[r.node].rank = r.firstRank;
            else cutting.push_back(r);
        }
        if (cutting.empty()) break;
        const size_t m = cutting.size();
        std::vector<int> slot(result.nodes_.size(), -1);
        for (size_t k = 0; k < m; ++k) slot[cutting[k].node] = static_cast<int>(k);

        // Each region's particle count and bounding box over all ranks.
        std::vector<double> lo(m*dim, huge);
        std::vector<double> hi(m*dim, -huge);
        std::vector<double> count(m, 0);
        for (size_t i = 0; i < n; ++i)
        {
            const int k = slot[where[i]];
            if (k < 0) continue;
            count[k] += weightOf(i);
            for (int d = 0; d < dim; ++d)
            {
                lo[k*dim + d] = std::min(lo[k*dim + d], x[i][d]);
                hi[k*dim + d] = std::max(hi[k*dim + d], x[i][d]);
            }
        }
        comm.sum(count);
        comm.min(lo);
        comm.max(hi);
        std::vector<int> axis(m, 0);
        std::vector<double> below(m), above(m);
        std::vector<double> target(m);
        for (size_t k = 0; k < m; ++k)
        {
            Vector boxLo, boxHi;
            for (int d = 0; d < dim; ++d)
            {
                boxLo[d] = count[k] > 0 ? lo[k*dim + d] : 0;
                boxHi[d] = count[k] > 0 ? hi[k*dim + d] : 0;
            }
            if (root)
            {
                rootLo = boxLo;
                rootHi = boxHi;
            }
            axis[k] = method.axis(boxLo, boxHi, rootLo, rootHi);
            below[k] = boxLo[axis[k]];
            above[k] = std::nextafter(boxHi[axis[k]], huge);
            const int lowRanks = cutting[k].ranks/2;
            target[k] = count[k]*lowRanks/cutting[k].ranks;
        }
        root = false;

        // Weighted medians by bisection: the count below the trial cut, summed over the ranks.
        std::vector<double> countBelow(m);
        for (int iteration = 0; iteration < medianIterations; ++iteration)
        {
            std::fill(countBelow.begin(), countBelow.end(), 0.0);
            for (size_t i = 0; i < n; ++i)
            {
                const int k = slot[where[i]];
                if (k >= 0 && x[i][axis[k]] < 0.5*(below[k] + above[k])) countBelow[k] += weightOf(i);
            }
            comm.sum(countBelow);
            for (size_t k = 0; k < m; ++k)
            {
                const double middle = 0.5*(below[k] + above[k]);
                if (countBelow[k] < target[k]) below[k] = middle;
                else above[k] = middle;
            }
        }

        // Cut, and send each particle to its side.
        std::vector<Region> next;
        for (size_t k = 0; k < m; ++k)
        {
            const Region& r = cutting[k];
            const int lowRanks = r.ranks/2;
            const int low = static_cast<int>(result.nodes_.size());
            result.nodes_.emplace_back();
            result.nodes_.emplace_back();
            Node& node = result.nodes_[r.node];
            node.axis = axis[k];
            node.cut = above[k];
            node.low = low;
            node.high = low + 1;
            next.push_back({low, r.firstRank, lowRanks});
            next.push_back({low + 1, r.firstRank + lowRanks, r.ranks - lowRanks});
        }
        for (size_t i = 0; i < n; ++i)
        {
            const Node& node = result.nodes_[where[i]];
            if (node.axis >= 0 && slot[where[i]] >= 0) where[i] = x[i][node.axis] < node.cut ? node.low : node.high;
        }
        open = std::move(next);
    }
    return result;
}

int Decomposition::owner(const Vector& x) const
{
    int k = 0;
    while (nodes_[k].axis >= 0) k = x[nodes_[k].axis] < nodes_[k].cut ? nodes_[k].low : nodes_[k].high;
    return nodes_[k].rank;
}

void Decomposition::ranksNear(const Vector& x, scalar width, std::vector<int>& ranks) const
{
    ranks.clear();
    collectNear(0, x, width, ranks);
}

void Decomposition::collectNear(int k, const Vector& x, scalar width, std::vector<int>& ranks) const
{
    const Node& node = nodes_[k];
    if (node.axis < 0)
    {
        ranks.push_back(node.rank);
        return;
    }
    // The low side holds the lower ranks, so the ranks come out ascending.
    if (x[node.axis] - width < node.cut) collectNear(node.low, x, width, ranks);
    if (x[node.axis] + width >= node.cut) collectNear(node.high, x, width, ranks);
}

std::string Decomposition::text() const
{
    std::ostringstream out;
    out << std::setprecision(17)
        << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
        << "    class       dictionary;\n    object      decomposition;\n}\n\n"
        << "// The cut tree: per node axis (-1 for a leaf), cut, low child, high child, rank.\n"
        << "numberOfSubdomains " << parts_ << ";\n"
        << "tree\n(\n";
    for (const Node& node : nodes_)
    {
        out << "    " << node.axis << " " << node.cut << " " << node.low << " " << node.high << " " << node.rank << "\n";
    }
    out << ");\n";
    return out.str();
}

Decomposition Decomposition::read(const Dictionary& dict)
{
    dict.checkKeys({"numberOfSubdomains", "tree"});
    Decomposition result;
    result.parts_ = dict.getBounded<int>("numberOfSubdomains", 1, 1 << 24);
    const auto values = dict.get<std::vector<double>>("tree");
    if (values.empty() || values.size() % nodeWidth != 0)
    {
        throw FatalError("the tree needs " + std::to_string(nodeWidth) + " values per node", dict.where("tree"));
    }
    const int count = static_cast<int>(values.size()/nodeWidth);
    result.nodes_.assign(static_cast<size_t>(count), Node());
    for (int k = 0; k < count; ++k)
    {
        Node& node = result.nodes_[k];
        const double* v = &values[static_cast<size_t>(k)*nodeWidth];
        node.axis = static_cast<int>(v[0]);
        node.cut = v[1];
        node.low = static_cast<int>(v[2]);
        node.high = static_cast<int>(v[3]);
        node.rank = static_cast<int>(v[4]);
        const bool leaf = node.axis == -1 && node.rank >= 0 && node.rank < result.parts_;
        const bool cut = node.axis >= 0 && node.axis < dim && node.low > k && node.low < count
            && node.high > k && node.high < count;
        if (!leaf && !cut)
        {
            throw FatalError("node " + std::to_string(k) + " of the tree is neither a leaf nor a cut", dict.where("tree"));
        }
    }
    return result;
}

bool Decomposition::operator==(const Decomposition& other) const
{
    if (parts_ != other.parts_ || nodes_.size() != other.nodes_.size()) return false;
    for (size_t k = 0; k < nodes_.size(); ++k)
    {
        const Node& a = nodes_[k];
        const Node& b = other.nodes_[k];
        if (a.axis != b.axis || a.low != b.low || a.high != b.high || a.rank != b.rank) return false;
        if (a.axis >= 0 && a.cut != b.cut) return false;
    }
    return true;
}

} // namespace gsph
