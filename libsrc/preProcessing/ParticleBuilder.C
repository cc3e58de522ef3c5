#include "preProcessing/ParticleBuilder.H"

namespace gsph
{

void ParticleBuilder::add(const Vector& x, const Vector& v, int type, int group, scalar volume)
{
    const size_t i = set_.nReal();
    set_.resize(i + 1);
    volume_.push_back(volume);
    set_.position[i] = x;
    set_.velocity[i] = v;
    set_.type[i] = type;
    set_.group[i] = group;
    set_.id[i] = static_cast<int>(i);
}

} // namespace gsph
