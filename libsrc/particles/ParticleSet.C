#include "particles/ParticleSet.H"

#include "core/FatalError.H"
#include "particles/ParticleType.H"

#include <algorithm>
#include <cmath>

namespace gsph
{

namespace
{

//- Reorder v so that new element k is old element order[k].
template<class T>
void applyOrder(std::vector<T>& v, const std::vector<int>& order)
{
    // One scratch array per element type and thread, reused from call to call.
    thread_local std::vector<T> result;
    result.resize(order.size());
    for (size_t k = 0; k < order.size(); ++k) result[k] = v[order[k]];
    v.swap(result);
}

//- Keep the elements of v flagged in keep.
template<class T>
void applyFilter(std::vector<T>& v, const std::vector<char>& keep)
{
    size_t out = 0;
    for (size_t k = 0; k < keep.size(); ++k)
    {
        if (keep[k]) v[out++] = v[k];
    }
    v.resize(out);
}

} // namespace

void ParticleSet::resize(size_t n)
{
    nReal_ = n;
    haloSource_.clear();
    haloSigns_.clear();
    haloOffset_.clear();
    processorHalo_ = ProcessorHalo();
    position.resize(n, Vector::Zero());
    velocity.resize(n, Vector::Zero());
    density.resize(n, 0.0);
    mass.resize(n, 0.0);
    type.resize(n, material);
    group.resize(n, 0);
    id.resize(n, 0);
    for (auto& e : extra) e.resize(n, 0.0);
}

int ParticleSet::addExtra(const std::string& name, const std::vector<int>& axes)
{
    extraAxes.resize(extra.size());
    const auto found = std::find(extraNames.begin(), extraNames.end(), name);
    if (found != extraNames.end())
    {
        const auto k = static_cast<size_t>(found - extraNames.begin());
        if (!axes.empty()) extraAxes[k] = axes;
        return static_cast<int>(k);
    }
    extraNames.push_back(name);
    extra.emplace_back(size(), 0.0);
    extraAxes.push_back(axes);
    return static_cast<int>(extra.size()) - 1;
}

scalar ParticleSet::extraSign(size_t e, const Vector& signs) const
{
    scalar sign = 1;
    for (const int d : extraAxes.at(e)) sign *= signs[d];
    return sign;
}

void ParticleSet::permute(const std::vector<int>& order)
{
    clearHalo();
    forEachField([&](auto& field) { applyOrder(field, order); });
}

void ParticleSet::filter(const std::vector<char>& keep)
{
    clearHalo();
    forEachField([&](auto& field) { applyFilter(field, keep); });
    nReal_ = position.size();
}

void ParticleSet::clearHalo()
{
    forEachField([&](auto& field) { field.resize(nReal_); });
    haloSource_.clear();
    haloSigns_.clear();
    haloOffset_.clear();
    processorHalo_ = ProcessorHalo();
}

void ParticleSet::setProcessorHalo(ProcessorHalo halo)
{
    processorHalo_ = std::move(halo);
    const size_t total = size() + processorHalo_.received();
    forEachField([&](auto& field) { field.resize(total); });
    exchangeState(true);
}

void ParticleSet::exchangeState(bool everything)
{
    using Copy = ProcessorHalo::Copy;
    const size_t first = nReal_ + haloSource_.size();
    const auto keep = [](size_t) { return false; };
    const auto same = [](const auto& value, const Copy&) { return value; };
    processorHalo_.exchange
    (
        position, first, [](const Vector& x, const Copy& c) { return Vector(c.signs.cwiseProduct(x) + c.offset); }, keep
    );
    processorHalo_.exchange(velocity, first, [](const Vector& v, const Copy& c) { return Vector(c.signs.cwiseProduct(v)); }, keep);
    processorHalo_.exchange(density, first, same, keep);
    for (size_t e = 0; e < extra.size(); ++e)
    {
        processorHalo_.exchange(extra[e], first, [&](scalar value, const Copy& c) { return extraSign(e, c.signs)*value; }, keep);
    }
    if (!everything) return;
    processorHalo_.exchange(mass, first, same, keep);
    processorHalo_.exchange(type, first, same, keep);
    processorHalo_.exchange(group, first, same, keep);
    processorHalo_.exchange(id, first, same, keep);
}

void ParticleSet::appendHalo(int source, const Vector& signs, const Vector& offset)
{
    haloSource_.push_back(source);
    haloSigns_.push_back(signs);
    haloOffset_.push_back(offset);
    position.push_back(signs.cwiseProduct(position[source]) + offset);
    velocity.push_back(signs.cwiseProduct(velocity[source]));
    density.push_back(density[source]);
    mass.push_back(mass[source]);
    type.push_back(type[source]);
    group.push_back(group[source]);
    id.push_back(id[source]);
    for (size_t e = 0; e < extra.size(); ++e) extra[e].push_back(extraSign(e, signs)*extra[e][source]);
}

void ParticleSet::updateHalo()
{
    for (size_t k = 0; k < haloSource_.size(); ++k)
    {
        const size_t i = nReal_ + k;
        const int s = haloSource_[k];
        const Vector& signs = haloSigns_[k];
        position[i] = signs.cwiseProduct(position[s]) + haloOffset_[k];
        velocity[i] = signs.cwiseProduct(velocity[s]);
        density[i] = density[s];
        for (size_t e = 0; e < extra.size(); ++e) extra[e][i] = extraSign(e, signs)*extra[e][s];
    }
    exchangeState(false);
}

void ParticleSet::mapReal(size_t i, const Vector& signs, const Vector& offset)
{
    position[i] = signs.cwiseProduct(position[i]) + offset;
    velocity[i] = signs.cwiseProduct(velocity[i]);
    for (size_t e = 0; e < extra.size(); ++e) extra[e][i] *= extraSign(e, signs);
}

size_t ParticleSet::nMaterial() const
{
    return static_cast<size_t>
    (
        std::count(type.begin(), type.begin() + nReal_, static_cast<int>(material))
    );
}

scalar ParticleSet::materialMass() const
{
    scalar total = 0;
    for (size_t i = 0; i < nReal_; ++i)
    {
        if (type[i] == material) total += mass[i];
    }
    return total;
}

FieldData ParticleSet::stateFields() const
{
    FieldData fields;
    fields.vectors["position"].assign(position.begin(), position.begin() + nReal_);
    fields.vectors["velocity"].assign(velocity.begin(), velocity.begin() + nReal_);
    fields.scalars["density"].assign(density.begin(), density.begin() + nReal_);
    fields.scalars["mass"].assign(mass.begin(), mass.begin() + nReal_);
    fields.labels["type"].assign(type.begin(), type.begin() + nReal_);
    fields.labels["group"].assign(group.begin(), group.begin() + nReal_);
    fields.labels["id"].assign(id.begin(), id.begin() + nReal_);
    for (size_t k = 0; k < extra.size(); ++k)
    {
        fields.scalars[extraNames[k]].assign(extra[k].begin(), extra[k].begin() + nReal_);
    }
    return fields;
}

ParticleSet ParticleSet::fromFields(const FieldData& fields, const std::string& where)
{
    ParticleSet p;
    const auto& pos = FieldData::require(fields.vectors, "position", where);
    p.resize(pos.size());
    p.position = pos;
    p.velocity = FieldData::require(fields.vectors, "velocity", where);
    p.density = FieldData::require(fields.scalars, "density", where);
    p.mass = FieldData::require(fields.scalars, "mass", where);
    p.type = FieldData::require(fields.labels, "type", where);
    p.group = FieldData::require(fields.labels, "group", where);
    p.id = FieldData::require(fields.labels, "id", where);
    const size_t n = pos.size();
    if
    (
        p.velocity.size() != n || p.density.size() != n || p.mass.size() != n
     || p.type.size() != n || p.group.size() != n || p.id.size() != n
    )
    {
        throw FatalError
        (
            "particle fields have different lengths (position has "
          + std::to_string(n) + ")",
            where
        );
    }
    for (size_t i = 0; i < n; ++i)
    {
        if (p.type[i] != material && p.type[i] != boundary)
        {
            throw FatalError
            (
                "field 'type' of particle " + std::to_string(i) + " is "
              + std::to_string(p.type[i]) + "; expected 0 (material) or 1 (boundary)",
                where
            );
        }
        const auto fail = [&](const std::string& field, const std::string& expected)
        {
            throw FatalError
            (
                "field '" + field + "' of particle " + std::to_string(i) + " (id " + std::to_string(p.id[i])
              + "): expected " + expected,
                where
            );
        };
        if (!(p.density[i] > 0) || !std::isfinite(p.density[i])) fail("density", "a positive finite number");
        if (!(p.mass[i] > 0) || !std::isfinite(p.mass[i])) fail("mass", "a positive finite number");
        if (!p.position[i].allFinite()) fail("position", "finite components");
        if (!p.velocity[i].allFinite()) fail("velocity", "finite components");
        if (p.id[i] < 0) fail("id", "a number of zero or more");
    }
    // Each particle's id is its own: it orders the reconstructed fields and the probes.
    std::vector<int> ids(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(ids.begin(), ids.end());
    const auto twice = std::adjacent_find(ids.begin(), ids.end());
    if (twice != ids.end())
    {
        throw FatalError("field 'id': two particles have id " + std::to_string(*twice) + "; expected each id once", where);
    }
    return p;
}

} // namespace gsph
