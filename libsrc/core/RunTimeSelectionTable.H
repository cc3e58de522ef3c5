#pragma once
// A name-to-factory table that each model joins from its own source file,
// so adding a model is adding a file (OpenFOAM's run-time selection).

#include "core/FatalError.H"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gsph
{

//- Registry of the models derived from Base, built from constructor arguments Args.
template<class Base, class... Args>
class RunTimeSelectionTable
{
public:
    //- A function that builds one model.
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    //- The table, created on first use (safe during static initialisation).
    static std::map<std::string, Factory>& table()
    {
        static std::map<std::string, Factory> models;
        return models;
    }

    //- The registered names, sorted.
    static std::vector<std::string> names()
    {
        std::vector<std::string> result;
        for (const auto& entry : table()) result.push_back(entry.first);
        return result;
    }

    //- The registered names, sorted, separated by spaces (for messages).
    static std::string joinedNames()
    {
        std::string result;
        for (const auto& n : names()) result += (result.empty() ? "" : " ") + n;
        return result;
    }

    //- Build the model called name; an unknown name lists the valid ones.
    static std::unique_ptr<Base> create
    (
        const std::string& kind,
        const std::string& name,
        const std::string& where,
        Args... args
    )
    {
        const auto found = table().find(name);
        if (found == table().end())
        {
            throw FatalError
            (
                "unknown " + kind + " '" + name + "'; valid choices are: " + joinedNames(),
                where
            );
        }
        return found->second(args...);
    }

    //- Joins the table when a static instance is constructed in a model's file.
    template<class Model>
    struct Add
    {
        //- Register Model under name.
        explicit Add(const std::string& name)
        {
            table()[name] = [](Args... args) -> std::unique_ptr<Base>
            {
                return std::make_unique<Model>(args...);
            };
        }
    };
};

} // namespace gsph
