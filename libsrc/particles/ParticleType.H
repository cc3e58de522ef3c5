#pragma once
// The two kinds of particle in one set.

namespace gsph
{

//- Material particles move with the flow; boundary particles are prescribed walls.
enum ParticleType : int
{
    material = 0,   //!< moves with the flow
    boundary = 1    //!< a wall, gate or plug particle with prescribed motion
};

} // namespace gsph
