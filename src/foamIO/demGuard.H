/*---------------------------------------------------------------------------*\
Description
    Helpers shared by the foamIO readers: run DEM-core code so that a
    dem::Error becomes a FatalIOError on the dictionary it came from, and turn
    the core's lists of valid model names into wordLists.

\*---------------------------------------------------------------------------*/

#ifndef demGuard_H
#define demGuard_H

#include "dictionary.H"
#include "error.H"
#include "wordList.H"

#include "dem/Error.hpp"

#include <exception>
#include <string>
#include <vector>

namespace Foam
{
namespace demIO
{

template<class F>
auto guarded(const dictionary& dict, F f) -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const dem::Error& e)
    {
        FatalIOErrorInFunction(dict) << e.what() << exit(FatalIOError);
        throw;  // not reached: FatalIOError exits
    }
}

//- Last line of defence: a dem::Error that escapes every guarded region
//  (a bug: each reader guards its own calls) still ends as a FatalError
//  with its message instead of `terminate called` and an abort.
inline void reportEscapedDemErrors()
{
    std::set_terminate([]
    {
        try
        {
            if (std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
        catch (...) {}
        std::abort();
    });
}

inline wordList toWordList(const std::vector<std::string>& names)
{
    wordList w(names.size());
    forAll(w, i) w[i] = names[i];
    return w;
}

} // End namespace demIO
} // End namespace Foam

#endif
