/*---------------------------------------------------------------------------*\
Description
    The pore water of every coupling, from constant/transportProperties
    (meshDarcy's names; measurementSphere reads the same file):

    \verbatim
    fluidBulkModulus    2.1e9;  // Kf [Pa], 0 < Kf <= 1e13
    permeability        1e-3;   // hydraulic conductivity k [m/s], 0 <= k <= 1e3
    rhoW                1000;   // [kg/m3], 0 < rhoW <= 1e5
    g                   9.81;   // [m/s2], 0 < g <= 1e3: turns k into the
                                // permeability k/(rhoW g) [m2/(Pa s)]; it is
                                // not the DEM's body force (demProperties gravity)
    \endverbatim

    Unknown entries are refused (the caller names the ones it reads besides
    the water's, e.g. meshDarcy's uniform `porosity`). The upper bounds are
    far beyond any soil and water and keep the fluid's matrix coefficients
    finite (1e300 overflowed into a floating-point trap).

SourceFiles
    waterProperties.C

\*---------------------------------------------------------------------------*/

#ifndef waterProperties_H
#define waterProperties_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{
namespace demIO
{

struct waterProperties
{
    //- Kf [Pa]; 0 when not given and not required
    scalar fluidBulkModulus = 0;
    //- Hydraulic conductivity k [m/s]
    scalar permeability = 0;
    scalar rhoW = 0;
    scalar g = 0;

    //- k/(rhoW g) [m2/(Pa s)]
    scalar conductivity() const { return permeability/(rhoW*g); }
};

//- Read and check the water of dict (constant/transportProperties).
//  fluidBulkModulus is required when needBulkModulus, else optional;
//  otherEntries are the caller's own entries of the same file.
waterProperties readWaterProperties
(
    const dictionary& dict,
    bool needBulkModulus,
    const wordList& otherEntries = wordList()
);

//- dict.get<scalar>(key), stopping unless it is finite, > 0 (or >= 0 if
//  zeroAllowed) and <= maxValue, naming the entry, the range and the unit.
scalar readBounded
(
    const dictionary& dict,
    const word& key,
    bool zeroAllowed,
    scalar maxValue,
    const char* unit
);

} // End namespace demIO
} // End namespace Foam

#endif
