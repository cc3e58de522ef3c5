#pragma once
// The subdomains of a decomposed run as a binary tree of axis-aligned cuts
// over all space: each cut sends x_axis < cut to its low side (the lower
// ranks) and the rest to its high side; each leaf is one rank. Every rank
// holds the same tree, so each knows who owns a point and whose subdomains
// lie within a distance of it (the processor halo). Built by weighted
// medians found in parallel; written with each processor time directory
// (uniform/decomposition) so a restart continues with the same cuts.

#include "core/Dimension.H"

#include <string>
#include <vector>

namespace gsph
{

class Communicator;
class DecompositionMethod;
class Dictionary;

//- A cut tree assigning every point of space to one of its ranks.
class Decomposition
{
public:
    //- One rank owning all space.
    Decomposition();

    //- Cut the particles at positions x[0..n) (those of this rank; all ranks
    //- call it together) into parts subdomains of equal total weight (each
    //- particle's weight[i], 1 if weight is empty), each cut along the axis
    //- method chooses.
    static Decomposition build
    (
        const DecompositionMethod& method,
        int parts,
        const std::vector<Vector>& x,
        const std::vector<double>& weight,
        size_t n,
        const Communicator& comm
    );

    //- Number of subdomains.
    int parts() const { return parts_; }

    //- The rank owning point x.
    int owner(const Vector& x) const;

    //- The ranks whose subdomains come within width of x (each axis
    //- separately), ascending, into ranks (cleared first).
    void ranksNear(const Vector& x, scalar width, std::vector<int>& ranks) const;

    //- The tree as the text of a uniform/decomposition dictionary.
    std::string text() const;

    //- Read the tree from a uniform/decomposition dictionary (errors name its file and key).
    static Decomposition read(const Dictionary& dict);

    //- True if both trees cut space the same way.
    bool operator==(const Decomposition& other) const;

private:
    //- One node: a cut (axis >= 0) with its two children, or a leaf (axis -1) of a rank.
    struct Node
    {
        //- Axis of the cut, -1 for a leaf.
        int axis = -1;
        //- Position of the cut.
        scalar cut = 0;
        //- Index of the low child.
        int low = -1;
        //- Index of the high child.
        int high = -1;
        //- The rank of a leaf.
        int rank = 0;
    };

    //- Add the ranks of node k's subtree near x to ranks.
    void collectNear(int k, const Vector& x, scalar width, std::vector<int>& ranks) const;

    //- The nodes, the root first.
    std::vector<Node> nodes_;
    //- Number of subdomains.
    int parts_ = 1;
};

} // namespace gsph
