#include "parallel/ProcessorDomain.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "parallel/Communicator.H"
#include "particles/ParticleSet.H"

#include <algorithm>

namespace gsph
{

ProcessorDomain::ProcessorDomain(const Dictionary& dict, Decomposition decomposition)
:
    method_(DecompositionMethod::create(dict)),
    weights_(dict),
    decomposition_(std::move(decomposition)),
    maxImbalance_(readMaxImbalance(dict))
{
    const int parts = dict.getBounded<int>("numberOfSubdomains", 1, 1 << 24);
    const Communicator& comm = Communicator::world();
    if (parts != comm.size() || decomposition_.parts() != comm.size())
    {
        throw FatalError
        (
            "the case is decomposed into " + std::to_string(decomposition_.parts()) + " subdomains and "
            "numberOfSubdomains is " + std::to_string(parts) + ", but the run has " + std::to_string(comm.size())
          + " ranks; run mpirun -np " + std::to_string(decomposition_.parts()) + " or decomposePar again",
            dict.where("numberOfSubdomains")
        );
    }
}

double ProcessorDomain::readMaxImbalance(const Dictionary& dict)
{
    const double value = dict.getOrDefaultBounded<double>("maxImbalance", 1.2, 0.0, 1e6);
    if (value > 0 && value <= 1)
    {
        throw FatalError
        (
            "expected 0 (never rebalance) or a ratio above 1 (the fullest rank's load over the mean), found "
          + dict.get<std::string>("maxImbalance"),
            dict.where("maxImbalance")
        );
    }
    return value;
}

double ProcessorDomain::imbalanceOf(const std::vector<double>& loads)
{
    double total = 0;
    double largest = 0;
    for (const double c : loads)
    {
        total += c;
        largest = std::max(largest, c);
    }
    return total > 0 ? largest*static_cast<double>(loads.size())/total : 1;
}

void ProcessorDomain::distribute(ParticleSet& particles)
{
    const Communicator& comm = Communicator::world();
    imbalance_ = imbalanceOf(comm.gather(weights_.total(particles.type, particles.nReal())));
    const bool rebalance = maxImbalance_ > 1 && imbalance_ > maxImbalance_;
    if (rebalance)
    {
        decomposition_ = Decomposition::build
        (
            *method_, comm.size(), particles.position, weights_.of(particles.type, particles.nReal()),
            particles.nReal(), comm
        );
    }
    migrated_ += migrate(particles, decomposition_);
    if (rebalance)
    {
        imbalanceAfter_ = imbalanceOf(comm.gather(weights_.total(particles.type, particles.nReal())));
        ++rebalances_;
    }
}

long ProcessorDomain::migrate(ParticleSet& particles, const Decomposition& decomposition)
{
    const Communicator& comm = Communicator::world();
    const size_t n = particles.nReal();
    const int me = comm.rank();
    const size_t nExtra = particles.extra.size();
    // One record per particle: position, velocity, density, mass, type, group, id, the extra fields.
    const size_t width = 2*dim + 5 + nExtra;
    std::vector<int> owner(n);
    std::vector<int> counts(static_cast<size_t>(comm.size()), 0);
    std::vector<char> keep(n, 1);
    long leaving = 0;
    for (size_t i = 0; i < n; ++i)
    {
        owner[i] = decomposition.owner(particles.position[i]);
        if (owner[i] == me) continue;
        keep[i] = 0;
        counts[owner[i]] += static_cast<int>(width);
        ++leaving;
    }
    if (!comm.any(leaving > 0)) return 0;
    std::vector<int> at(static_cast<size_t>(comm.size()), 0);
    for (int r = 1; r < comm.size(); ++r) at[r] = at[r - 1] + counts[r - 1];
    std::vector<double> send(static_cast<size_t>(at.back() + counts.back()));
    for (size_t i = 0; i < n; ++i)
    {
        if (keep[i]) continue;
        double* out = &send[static_cast<size_t>(at[owner[i]])];
        at[owner[i]] += static_cast<int>(width);
        for (int d = 0; d < dim; ++d)
        {
            out[d] = particles.position[i][d];
            out[dim + d] = particles.velocity[i][d];
        }
        out[2*dim] = particles.density[i];
        out[2*dim + 1] = particles.mass[i];
        out[2*dim + 2] = particles.type[i];
        out[2*dim + 3] = particles.group[i];
        out[2*dim + 4] = particles.id[i];
        for (size_t e = 0; e < nExtra; ++e) out[2*dim + 5 + e] = particles.extra[e][i];
    }
    const std::vector<int> incoming = comm.exchangeCounts(counts);
    const std::vector<double> received = comm.allToAll(send, counts, incoming);
    particles.filter(keep);
    const size_t kept = particles.nReal();
    const size_t arrived = received.size()/width;
    particles.resize(kept + arrived);
    for (size_t k = 0; k < arrived; ++k)
    {
        const double* in = &received[k*width];
        const size_t i = kept + k;
        for (int d = 0; d < dim; ++d)
        {
            particles.position[i][d] = in[d];
            particles.velocity[i][d] = in[dim + d];
        }
        particles.density[i] = in[2*dim];
        particles.mass[i] = in[2*dim + 1];
        particles.type[i] = static_cast<int>(in[2*dim + 2]);
        particles.group[i] = static_cast<int>(in[2*dim + 3]);
        particles.id[i] = static_cast<int>(in[2*dim + 4]);
        for (size_t e = 0; e < nExtra; ++e) particles.extra[e][i] = in[2*dim + 5 + e];
    }
    return leaving;
}

} // namespace gsph
