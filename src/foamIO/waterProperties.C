#include "waterProperties.H"
#include "demDictionaries.H"
#include "error.H"

#include <cmath>

namespace Foam
{
namespace demIO
{

scalar readBounded
(
    const dictionary& dict,
    const word& key,
    bool zeroAllowed,
    scalar maxValue,
    const char* unit
)
{
    const scalar value = dict.get<scalar>(key);
    if (!std::isfinite(value) || value < 0 || (!zeroAllowed && value == 0) || value > maxValue)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is " << value << "; it must be "
            << (zeroAllowed ? "non-negative" : "positive") << " and at most "
            << maxValue << " " << unit << " (the physical range, with a wide margin)"
            << exit(FatalIOError);
    }
    return value;
}


waterProperties readWaterProperties
(
    const dictionary& dict,
    bool needBulkModulus,
    const wordList& otherEntries
)
{
    wordList allowed{"FoamFile", "fluidBulkModulus", "permeability", "rhoW", "g"};
    allowed.append(otherEntries);
    checkEntries(dict, allowed);

    waterProperties w;
    if (needBulkModulus || dict.found("fluidBulkModulus"))
    {
        w.fluidBulkModulus = readBounded(dict, "fluidBulkModulus", false, 1e13, "Pa");
    }
    w.permeability = readBounded(dict, "permeability", true, 1e3, "m/s");
    w.rhoW = readBounded(dict, "rhoW", false, 1e5, "kg/m3");
    w.g = readBounded(dict, "g", false, 1e3, "m/s2");
    return w;
}

} // End namespace demIO
} // End namespace Foam
