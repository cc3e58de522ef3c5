#include "core/Profiler.H"

namespace gsph
{

std::string Profiler::name(Part part)
{
    switch (part)
    {
        case neighbourSearch: return "neighbour search";
        case interactions: return "interactions";
        case integration: return "integration";
        case output: return "output";
        default: return "total";
    }
}

} // namespace gsph
