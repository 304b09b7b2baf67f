#include "couplingModels.H"

#include "demDictionaries.H"
#include "demGuard.H"
#include "triaxialIO.H"
#include "meshCouplingIO.H"

namespace Foam
{
namespace poroDem
{

namespace
{
std::unique_ptr<lab::PorePressureCoupling> newNone(const couplingInput&)
{
    return std::make_unique<lab::DrainedCoupling>();
}

std::unique_ptr<lab::PorePressureCoupling> newConstantVolume(const couplingInput&)
{
    return std::make_unique<lab::ConstantVolumeCoupling>();
}

std::unique_ptr<lab::PorePressureCoupling> newMeasurementSphere(const couplingInput& in)
{
    return demIO::newMeasurementSphereCoupling(in.dict, in.runTime, in.world, in.cell);
}

std::unique_ptr<lab::PorePressureCoupling> newMeshDarcy(const couplingInput& in)
{
    return newMeshDarcyCoupling(in.dict, in.runTime, in.mesh, in.world, in.cell);
}
}


const std::vector<couplingModel>& couplingModels()
{
    // parallel: none and constantVolume (the laboratory's measurements are
    // reduced over the ranks), meshDarcy (its kernel deposit and forces
    // across the processors' parts of the mesh; it refuses its serial-only
    // options itself); measurementSphere needs a halo of spheres
    // (doc/parallel.md)
    //   name                needsFvMesh undrainedLoading parallel create  connectOutput
    static const std::vector<couplingModel> models
    {
        {"none",              false, false, true,  newNone,              nullptr},
        {"constantVolume",    false, false, true,  newConstantVolume,    nullptr},
        {"measurementSphere", false, false, false, newMeasurementSphere, nullptr},
        {"meshDarcy",         true,  true,  true,  newMeshDarcy,         connectMeshDarcyOutput},
    };
    return models;
}


wordList couplingModelNames()
{
    wordList names;
    for (const couplingModel& m : couplingModels()) names.append(m.name);
    return names;
}


wordList undrainedLoadingCouplings()
{
    wordList names;
    for (const couplingModel& m : couplingModels())
    {
        if (m.undrainedLoading) names.append(m.name);
    }
    return names;
}


const couplingModel& selectCouplingModel(const dictionary* dict)
{
    const word name = dict ? demIO::readModelName(*dict, "couplingModel", couplingModelNames()) : word("none");
    for (const couplingModel& m : couplingModels())
    {
        if (m.name == name) return m;
    }
    return couplingModels().front();  // not reached: readModelName refuses others
}

} // End namespace poroDem
} // End namespace Foam
