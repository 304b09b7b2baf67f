#include "meshCouplingIO.H"
#include "meshDarcyCoupling.H"

#include "demDictionaries.H"

namespace Foam
{
namespace poroDem
{

std::unique_ptr<lab::PorePressureCoupling> newMeshDarcyCoupling
(
    const dictionary& dict,
    Time& runTime,
    fvMesh* mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell
)
{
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


void connectMeshDarcyOutput
(
    lab::PorePressureCoupling& coupling,
    demIO::demOutput& output,
    const dem::World& world
)
{
    // A continued run reads the fluid state of <time>/uniform/meshDarcyState
    // back (triaxial stages: resumeShearing / resumeUndrainedLoading; a
    // static scene: at its first step).
    auto* md = &dynamic_cast<meshDarcyCoupling&>(coupling);
    const dem::World* w = &world;
    output.setFieldWriter
    (
        [md, w]
        {
            // (parallel: each rank's own, in its processor directory)
            const bool wrote = md->writeFields(w->particles);
            return wrote ? wordList{"meshDarcyState"} : wordList();
        }
    );
    output.setParticlePressure
    (
        [md, w](std::vector<double>& pp) { return md->particlePressure(w->particles, pp); }
    );
}

} // End namespace poroDem
} // End namespace Foam
