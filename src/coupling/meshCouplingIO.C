#include "meshCouplingIO.H"
#include "meshDarcyCoupling.H"

#include "IOdictionary.H"
#include "demDictionaries.H"
#include "demGuard.H"
#include "triaxialIO.H"

namespace Foam
{
namespace poroDem
{

wordList couplingModelNames()
{
    wordList names(demIO::toWordList(lab::couplingModelNames()));
    names.append("meshDarcy");
    return names;
}


bool couplingNeedsFvMesh(const Time& runTime)
{
    // An unreadable file stops here (demIO::optionalDictionary), before the mesh is read
    const autoPtr<IOdictionary> dict = demIO::optionalDictionary(runTime, "couplingProperties");
    return dict && dict->getOrDefault<word>("couplingModel", "none") == "meshDarcy";
}


std::unique_ptr<lab::PorePressureCoupling> readCoupling
(
    Time& runTime,
    fvMesh* mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell
)
{
    const autoPtr<IOdictionary> dictPtr = demIO::optionalDictionary(runTime, "couplingProperties");
    if (!dictPtr)
    {
        return demIO::readCoupling(runTime, world, cell);
    }
    const IOdictionary& dict = *dictPtr;
    const word name = demIO::readModelName(dict, "couplingModel", couplingModelNames());
    if (name != "meshDarcy")
    {
        return demIO::readCoupling(runTime, world, cell);
    }

    Info<< "Pore-pressure coupling: " << name << nl;
    demIO::checkEntries(dict, {"FoamFile", "couplingModel", "meshDarcyCoeffs"});
    if (!mesh)
    {
        FatalIOErrorInFunction(dict)
            << "couplingModel meshDarcy solves the pore pressure on a background mesh:"
            << " the case needs constant/polyMesh (run blockMesh)" << exit(FatalIOError);
    }
    if (!dict.isDict("meshDarcyCoeffs"))
    {
        FatalIOErrorInFunction(dict)
            << "couplingModel meshDarcy needs a sub-dictionary meshDarcyCoeffs"
            << " { couplingInterval <DEM steps>; mapping kernel; particleForce darcy; }"
            << " in " << dict.name() << exit(FatalIOError);
    }
    return std::make_unique<meshDarcyCoupling>
    (
        runTime, *mesh, dict.subDict("meshDarcyCoeffs"), world, cell
    );
}

} // End namespace poroDem
} // End namespace Foam
