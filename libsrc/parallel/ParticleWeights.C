#include "parallel/ParticleWeights.H"

#include "io/Dictionary.H"
#include "particles/ParticleType.H"

namespace gsph
{

ParticleWeights::ParticleWeights(const Dictionary& dict)
{
    if (!dict.found("weights")) return;
    const Dictionary& weights = dict.subDict("weights");
    weights.checkKeys({"material", "boundary"});
    material_ = weights.getOrDefaultBounded<double>("material", material_, 1e-6, 1e6);
    boundary_ = weights.getOrDefaultBounded<double>("boundary", boundary_, 1e-6, 1e6);
}

double ParticleWeights::of(int type) const
{
    return type == material ? material_ : boundary_;
}

std::vector<double> ParticleWeights::of(const std::vector<int>& type, size_t n) const
{
    std::vector<double> weight(n);
    for (size_t i = 0; i < n; ++i) weight[i] = of(type[i]);
    return weight;
}

double ParticleWeights::total(const std::vector<int>& type, size_t n) const
{
    double sum = 0;
    for (size_t i = 0; i < n; ++i) sum += of(type[i]);
    return sum;
}

} // namespace gsph
