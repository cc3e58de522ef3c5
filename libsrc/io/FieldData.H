#pragma once
// The per-particle fields handed to a writer, grouped by kind and keyed by name.

#include "core/Dimension.H"
#include "core/FatalError.H"

#include <map>
#include <string>
#include <vector>

namespace gsph
{

//- Named per-particle fields of the three kinds a case stores.
struct FieldData
{
    //- Scalar fields (density, pressure, ...).
    std::map<std::string, std::vector<scalar>> scalars;
    //- Vector fields (velocity, ...).
    std::map<std::string, std::vector<Vector>> vectors;
    //- Integer fields (particle type, ...).
    std::map<std::string, std::vector<int>> labels;

    //- The field called name of fields (scalars, vectors or labels); error at where if it is missing.
    template<class Field>
    static const Field& require(const std::map<std::string, Field>& fields, const std::string& name, const std::string& where)
    {
        const auto found = fields.find(name);
        if (found == fields.end())
        {
            throw FatalError("expected the field '" + name + "', found none", where);
        }
        return found->second;
    }

    //- The common length of all fields, 0 if there are none; throws if they disagree.
    size_t size() const
    {
        bool found = false;
        size_t common = 0;
        std::string first;
        auto check = [&](const std::string& name, size_t n)
        {
            if (!found)
            {
                found = true;
                common = n;
                first = name;
            }
            else if (n != common)
            {
                throw FatalError
                (
                    "field '" + name + "' has " + std::to_string(n)
                  + " values but field '" + first + "' has " + std::to_string(common),
                    "FieldData"
                );
            }
        };
        for (const auto& [name, field] : scalars)
        {
            check(name, field.size());
        }
        for (const auto& [name, field] : vectors)
        {
            check(name, field.size());
        }
        for (const auto& [name, field] : labels)
        {
            check(name, field.size());
        }
        return common;
    }
};

} // namespace gsph
