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

namespace
{
IOobject couplingPropertiesIO(const Time& runTime)
{
    return IOobject("couplingProperties", runTime.constant(), runTime,
                    IOobject::READ_IF_PRESENT, IOobject::NO_WRITE);
}
}


wordList couplingModelNames()
{
    wordList names(demIO::toWordList(lab::couplingModelNames()));
    names.append("meshDarcy");
    return names;
}


bool couplingNeedsFvMesh(const Time& runTime)
{
    IOobject io(couplingPropertiesIO(runTime));
    if (!io.typeHeaderOk<IOdictionary>(true)) return false;
    const IOdictionary dict(io);
    return dict.getOrDefault<word>("couplingModel", "none") == "meshDarcy";
}


std::unique_ptr<lab::PorePressureCoupling> readCoupling
(
    Time& runTime,
    fvMesh* mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell
)
{
    IOobject io(couplingPropertiesIO(runTime));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return demIO::readCoupling(runTime, world);
    }
    const IOdictionary dict(io);
    const word name = demIO::readModelName(dict, "couplingModel", couplingModelNames());
    if (name != "meshDarcy")
    {
        return demIO::readCoupling(runTime, world);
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
            << " { couplingInterval <DEM steps>; mapping subParticle; particleForce darcy; }"
            << " in " << dict.name() << exit(FatalIOError);
    }
    return std::make_unique<meshDarcyCoupling>
    (
        runTime, *mesh, dict.subDict("meshDarcyCoeffs"), world, cell
    );
}

} // End namespace poroDem
} // End namespace Foam
