#pragma once
// The cost of a particle in the pair loops, by kind, which the decomposition
// balances (decomposeParDict: weights { material 4; boundary 1; }). A wall
// particle skips the momentum and viscous terms of its pairs with other wall
// particles; a material particle does all of them. The default ratio 4 is
// measured on the 3D channel collapse (stress tensor, mu(I)) on two ranks over
// 250 steps: a material particle cost 5.2 times a wall particle when one rank
// held every material particle, 3.6 times when the walls were split by load
// (walls next to the material cost more than walls far from it).

#include <string>
#include <vector>

namespace gsph
{

class Dictionary;

//- The weight of each kind of particle for load balancing.
class ParticleWeights
{
public:
    //- Read the optional 'weights' block of decomposeParDict.
    explicit ParticleWeights(const Dictionary& decomposeParDict);

    //- The weight of a particle of the given type.
    double of(int type) const;

    //- The weight of each of the first n particles of the given types.
    std::vector<double> of(const std::vector<int>& type, size_t n) const;

    //- The total weight of the first n particles.
    double total(const std::vector<int>& type, size_t n) const;

private:
    //- Weight of a material particle.
    double material_ = 4;
    //- Weight of a boundary particle.
    double boundary_ = 1;
};

} // namespace gsph
