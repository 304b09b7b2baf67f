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

inline wordList toWordList(const std::vector<std::string>& names)
{
    wordList w(names.size());
    forAll(w, i) w[i] = names[i];
    return w;
}

} // End namespace demIO
} // End namespace Foam

#endif
