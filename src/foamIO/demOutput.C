#include "demOutput.H"
#include "demDictionaries.H"
#include "restartState.H"
#include "IOField.H"
#include "OSspecific.H"
#include "passiveParticleCloud.H"

#include "dem/PackingIO.hpp"
#include "dem/Restart.hpp"

#include <algorithm>

namespace Foam
{
namespace demIO
{

demOutput::demOutput(const Time& runTime, const dem::World& world, const polyMesh* mesh,
                     label progressInterval, const word& cloudName)
:
    runTime_(runTime),
    world_(world),
    mesh_(mesh),
    cloudName_(cloudName),
    progressInterval_(max(progressInterval, label(1))),
    stepsAtStart_(label(world.stepCount())),
    logDir_(runTime.path()/"postProcessing"/"dem"/runTime.timeName())
{}


void demOutput::openLog()
{
    mkDir(logDir_);
    log_.reset(new OFstream(logDir_/"dem.dat"));
    OFstream& os = *log_;
    os << "# time step kineticEnergy nContacts maxSpeed";
    for (const auto& w : world_.walls) os << " normalForce_" << w->name().c_str();
    os << nl;
}


void demOutput::writeFields(const polyMesh* cloudMesh) const
{
    const polyMesh* mesh = cloudMesh ? cloudMesh : mesh_;
    const fileName uniformDir = runTime_.timePath()/"uniform";
    mkDir(uniformDir);
    beginStateWrite(uniformDir);
    // demParticles.dat, demWalls.dat, demContacts.dat: an exact restart
    dem::writeRestart(uniformDir, world_);
    DynamicList<word> files{"demParticles.dat", "demWalls.dat", "demContacts.dat"};
    if (stateWriter_) files.append(stateWriter_(uniformDir));
    if (fieldWriter_) files.append(fieldWriter_());
    if (mesh) writeCloud(*mesh);
    // Last: the time's state is complete (what a continued run requires)
    markStateComplete(uniformDir, files);
}


void demOutput::writeCloud(const polyMesh& cloudMesh) const
{
    const polyMesh* mesh = &cloudMesh;

    // A lagrangian cloud: each particle must sit in a mesh cell. Particles
    // outside the mesh are left out of the cloud (but not of the text file).
    const dem::Particles& p = world_.particles;
    // An empty cloud: the (mesh, name) constructor would read the cloud
    // already in this time directory (a rerun) and append to it.
    passiveParticleCloud cloud(*mesh, cloudName_, IDLList<passiveParticle>());
    DynamicList<label> inCloud(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const vector x = toVector(p.x[i]);
        const label celli = mesh->findCell(x);
        if (celli < 0) continue;
        cloud.addParticle(new passiveParticle(*mesh, x, celli));
        inCloud.append(label(i));
    }
    if (inCloud.size() < label(p.size()))
    {
        WarningInFunction
            << p.size() - inCloud.size() << " of " << p.size()
            << " particles are outside the mesh and not in cloud " << cloudName_ << endl;
    }

    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), inCloud.size());
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), inCloud.size());
    IOField<vector> omega(cloud.fieldIOobject("omega", IOobject::NO_READ), inCloud.size());
    IOField<vector> F(cloud.fieldIOobject("F", IOobject::NO_READ), inCloud.size());
    IOField<label> id(cloud.fieldIOobject("demId", IOobject::NO_READ), inCloud.size());
    forAll(inCloud, k)
    {
        const label i = inCloud[k];
        d[k] = 2*p.radius[i];
        U[k] = toVector(p.v[i]);
        omega[k] = toVector(p.omega[i]);
        F[k] = toVector(p.force[i]);
        id[k] = label(p.id[i]);
    }
    std::vector<double> pp;
    if (particlePressure_ && particlePressure_(pp))
    {
        IOField<scalar> pField(cloud.fieldIOobject("p", IOobject::NO_READ), inCloud.size());
        forAll(inCloud, k) pField[k] = pp[inCloud[k]];
        pField.write();
    }
    cloud.write();
    d.write();
    U.write();
    omega.write();
    F.write();
    id.write();
}


void demOutput::writeLog()
{
    const dem::Particles& p = world_.particles;
    double maxSpeed2 = 0;
    for (const auto& v : p.v) maxSpeed2 = std::max(maxSpeed2, v.squaredNorm());
    label nContacts = 0;
    world_.forEachContact([&](const dem::ContactRecord&) { ++nContacts; });
    const dem::Energies e = world_.energies();

    if (!log_) openLog();
    OFstream& os = *log_;
    os << world_.time() << ' ' << label(world_.stepCount()) << ' '
       << e.translational + e.rotational << ' ' << nContacts << ' ' << std::sqrt(maxSpeed2);
    for (const auto& w : world_.walls) os << ' ' << w->normalForce;
    os << endl;  // flush: the log stays readable if the run stops
}


void demOutput::progress(bool force) const
{
    const label step = label(world_.stepCount());
    const label done = step - stepsAtStart_;
    if (!force && done % progressInterval_ != 0) return;

    const scalar t0 = runTime_.startTime().value();
    const scalar fraction = (world_.time() - t0)/max(runTime_.endTime().value() - t0, SMALL);
    const scalar elapsed = clock_.elapsedTime();
    const scalar eta = fraction > 0 ? elapsed*(1 - fraction)/fraction : 0;
    double maxSpeed2 = 0;
    for (const auto& v : world_.particles.v) maxSpeed2 = std::max(maxSpeed2, v.squaredNorm());
    const dem::Energies e = world_.energies();

    Info<< "Step " << step << "  t = " << world_.time() << " s  ("
        << label(100*fraction) << "%)  elapsed " << label(elapsed + 0.5) << " s  ETA "
        << label(eta + 0.5) << " s  KE = " << e.translational + e.rotational
        << " J  max|U| = " << std::sqrt(maxSpeed2) << " m/s  lists built "
        << label(world_.neighbours().builds()) << nl;
}

} // End namespace demIO
} // End namespace Foam
