#pragma once
// Structure-of-arrays particle fields: material and boundary particles in one
// set, real particles first, then halo copies (periodic images and mirror
// images across symmetry planes), each its source seen through a reflection
// and a shift: x' = S x + b with S = diag(signs), signs +1 or -1 per axis;
// last, in a decomposed run, the copies other ranks send (ProcessorHalo),
// seen the same way.

#include "core/Dimension.H"
#include "io/FieldData.H"
#include "parallel/ProcessorHalo.H"
#include "particles/ParticleType.H"

#include <string>
#include <vector>

namespace gsph
{

//- The state of every particle, one array per field.
class ParticleSet
{
public:
    //- Positions.
    std::vector<Vector> position;
    //- Velocities.
    std::vector<Vector> velocity;
    //- Densities.
    std::vector<scalar> density;
    //- Masses.
    std::vector<scalar> mass;
    //- ParticleType of each particle (0 material, 1 boundary).
    std::vector<int> type;
    //- Boundary group (0 for material; walls and gates get their own numbers).
    std::vector<int> group;
    //- Permanent identity, kept through reordering and removal.
    std::vector<int> id;
    //- Extra per-particle state some models carry (e.g. a stress tensor), by name.
    std::vector<std::vector<scalar>> extra;
    //- Names of the extra state fields.
    std::vector<std::string> extraNames;
    //- The axes of each extra field as a tensor component (empty for a scalar,
    //- {0} for an x component, {0, 1} for an xy one): a reflection of axis d
    //- flips its sign once for every time d appears.
    std::vector<std::vector<int>> extraAxes;

    //- Number of real (non-halo) particles.
    size_t nReal() const { return nReal_; }

    //- Number of particles including halo copies.
    size_t size() const { return position.size(); }

    //- Resize every field to n real particles and no halo.
    void resize(size_t n);

    //- Add an extra state field (zero-initialised) as a component along axes,
    //- or give an existing one those axes (if any are given), and return its index.
    int addExtra(const std::string& name, const std::vector<int>& axes = {});

    //- Reorder the real particles: new particle k is old particle order[k]. Drops the halo.
    void permute(const std::vector<int>& order);

    //- Keep only the real particles for which keep[i] is true. Drops the halo.
    void filter(const std::vector<char>& keep);

    //- Drop the halo copies.
    void clearHalo();

    //- Append a halo copy of real particle source seen through the reflection
    //- signs and then shifted by offset.
    void appendHalo(int source, const Vector& signs, const Vector& offset);

    //- Append the copies other ranks send (after the local ones; collective
    //- among the neighbouring ranks).
    void setProcessorHalo(ProcessorHalo halo);

    //- The processor copies' exchange (empty in a serial run).
    const ProcessorHalo& processorHalo() const { return processorHalo_; }

    //- Refresh the halo copies from their sources (positions mapped again).
    void updateHalo();

    //- Map real particle i in place through the reflection signs and the
    //- shift offset: its position, velocity and extra fields.
    void mapReal(size_t i, const Vector& signs, const Vector& offset);

    //- Source particle of each halo copy.
    const std::vector<int>& haloSource() const { return haloSource_; }

    //- Give the halo entries of a derived per-particle field (sized size()) the
    //- values of their sources seen through the copies' reflections (scalars
    //- as they are, vectors S v, tensors S T S); only those of boundary
    //- particles if wallsOnly.
    template<class T>
    void copyToHalo(std::vector<T>& field, bool wallsOnly = false) const
    {
        for (size_t k = 0; k < haloSource_.size(); ++k)
        {
            const size_t copy = nReal_ + k;
            if (wallsOnly && type[copy] != boundary) continue;
            field[copy] = reflected(field[haloSource_[k]], haloSigns_[k]);
        }
        const size_t first = nReal_ + haloSource_.size();
        processorHalo_.exchange
        (
            field, first,
            [](const T& value, const ProcessorHalo::Copy& c) { return reflected(value, c.signs); },
            [&](size_t k) { return wallsOnly && type[first + k] != boundary; }
        );
    }

    //- A scalar seen through a reflection: unchanged.
    static scalar reflected(scalar value, const Vector&) { return value; }

    //- A vector seen through the reflection signs: S v.
    static Vector reflected(const Vector& v, const Vector& signs) { return signs.cwiseProduct(v); }

    //- A tensor seen through the reflection signs: S T S.
    static Tensor reflected(const Tensor& t, const Vector& signs)
    {
        return (t.array()*(signs*signs.transpose()).array()).matrix();
    }

    //- Number of material particles.
    size_t nMaterial() const;

    //- Total mass of the material particles.
    scalar materialMass() const;

    //- The state fields of the real particles, for writing.
    FieldData stateFields() const;

    //- Build from state fields read from a time directory; where names it for errors.
    static ParticleSet fromFields(const FieldData& fields, const std::string& where);

private:
    //- The sign extra field e takes under the reflection signs.
    scalar extraSign(size_t e, const Vector& signs) const;

    //- Refresh the processor copies of the state fields (all of them if
    //- everything, else those that change within a step).
    void exchangeState(bool everything);

    //- Apply f to every per-particle field (the extra fields included).
    template<class Function>
    void forEachField(Function&& f)
    {
        f(position);
        f(velocity);
        f(density);
        f(mass);
        f(type);
        f(group);
        f(id);
        for (auto& e : extra) f(e);
    }

    //- Number of real particles.
    size_t nReal_ = 0;
    //- Source index of each halo copy.
    std::vector<int> haloSource_;
    //- Reflection signs of each halo copy.
    std::vector<Vector> haloSigns_;
    //- Shift of each halo copy after its reflection.
    std::vector<Vector> haloOffset_;
    //- The copies exchanged with other ranks.
    ProcessorHalo processorHalo_;
};

} // namespace gsph
