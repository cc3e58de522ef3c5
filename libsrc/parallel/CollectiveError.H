#pragma once
// An error every rank of a parallel run throws together, after a collective
// check (Communicator::throwIfAnyFailed): the master reports it and every
// rank exits cleanly; any other FatalError on one rank aborts all ranks.

#include "core/FatalError.H"

namespace gsph
{

//- A FatalError thrown by every rank at once.
class CollectiveError : public FatalError
{
public:
    //- The reason and where it happened, as for FatalError.
    using FatalError::FatalError;
};

} // namespace gsph
