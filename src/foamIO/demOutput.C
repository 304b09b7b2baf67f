#include "demOutput.H"
#include "demDictionaries.H"
#include "restartState.H"
#include "IOField.H"
#include "OSspecific.H"
#include "passiveParticleCloud.H"
#include "PstreamBuffers.H"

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
    // (a parallel run: one log of the whole run, in the case, by the master)
    logDir_(runTime.globalPath()/"postProcessing"/"dem"/runTime.timeName())
{}


namespace
{
// One particle of the cloud: x, d, U, omega, F, demId, p
constexpr label recordSize = 15;
}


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
    // A parallel run: each processor's cloud holds the particles in its part
    // of the mesh, wherever the DEM's decomposition put them (the two are
    // not co-located), so that reconstructPar gives the serial cloud.
    const dem::Particles& p = world_.particles;
    std::vector<double> pp;
    const bool withPressure = particlePressure_ && particlePressure_(pp);
    DynamicList<scalar> records(recordSize*label(p.size()));
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const dem::Vec3 &x = p.x[i], &v = p.v[i], &w = p.omega[i], &f = p.force[i];
        for (const scalar a : {x.x(), x.y(), x.z(), 2*p.radius[i], v.x(), v.y(), v.z(), w.x(), w.y(), w.z(),
                               f.x(), f.y(), f.z(), scalar(p.id[i]), withPressure ? pp[i] : 0.0})
        {
            records.append(a);
        }
    }

    // An empty cloud: the (mesh, name) constructor would read the cloud
    // already in this time directory (a rerun) and append to it.
    passiveParticleCloud cloud(*mesh, cloudName_, IDLList<passiveParticle>());
    DynamicList<scalar> inCloud, outside;
    auto place = [&](const UList<scalar>& r)
    {
        for (label k = 0; k + recordSize <= r.size(); k += recordSize)
        {
            const vector x(r[k], r[k + 1], r[k + 2]);
            const label celli = mesh->findCell(x);
            if (celli < 0)
            {
                for (label j = 0; j < recordSize; ++j) outside.append(r[k + j]);
                continue;
            }
            cloud.addParticle(new passiveParticle(*mesh, x, celli));
            for (label j = 0; j < recordSize; ++j) inCloud.append(r[k + j]);
        }
    };
    place(records);
    if (Pstream::parRun())
    {
        // The particles outside this processor's mesh go to every other one,
        // which keeps those inside its part.
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label r = 0; r < Pstream::nProcs(); ++r)
        {
            if (r == Pstream::myProcNo()) continue;
            UOPstream os(r, buffers);
            os << outside;
        }
        buffers.finishedSends();
        outside.clear();
        for (label r = 0; r < Pstream::nProcs(); ++r)
        {
            if (r == Pstream::myProcNo()) continue;
            UIPstream is(r, buffers);
            const scalarList received(is);
            place(received);
        }
    }
    const label nTotal = label(world_.sumOverRanks(scalar(p.size())));
    const label nInCloud = returnReduce(label(inCloud.size()/recordSize), sumOp<label>());
    if (nInCloud < nTotal)
    {
        WarningInFunction
            << nTotal - nInCloud << " of " << nTotal
            << " particles are outside the mesh and not in cloud " << cloudName_ << endl;
    }

    const label n = inCloud.size()/recordSize;
    IOField<scalar> d(cloud.fieldIOobject("d", IOobject::NO_READ), n);
    IOField<vector> U(cloud.fieldIOobject("U", IOobject::NO_READ), n);
    IOField<vector> omega(cloud.fieldIOobject("omega", IOobject::NO_READ), n);
    IOField<vector> F(cloud.fieldIOobject("F", IOobject::NO_READ), n);
    IOField<label> id(cloud.fieldIOobject("demId", IOobject::NO_READ), n);
    for (label k = 0; k < n; ++k)
    {
        const scalar* r = inCloud.cdata() + recordSize*k;
        d[k] = r[3];
        U[k] = vector(r[4], r[5], r[6]);
        omega[k] = vector(r[7], r[8], r[9]);
        F[k] = vector(r[10], r[11], r[12]);
        id[k] = label(r[13]);
    }
    if (withPressure)
    {
        IOField<scalar> pField(cloud.fieldIOobject("p", IOobject::NO_READ), n);
        for (label k = 0; k < n; ++k) pField[k] = inCloud[recordSize*k + 14];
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
    for (std::size_t i = 0; i < p.size(); ++i) maxSpeed2 = std::max(maxSpeed2, p.v[i].squaredNorm());
    maxSpeed2 = world_.maxOverRanks(maxSpeed2);
    label nContacts = 0;
    world_.forEachContact([&](const dem::ContactRecord&) { ++nContacts; });
    nContacts = label(world_.sumOverRanks(scalar(nContacts)));
    dem::Energies e = world_.energies();
    e.translational = world_.sumOverRanks(e.translational);
    e.rotational = world_.sumOverRanks(e.rotational);

    if (!Pstream::master()) return;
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
    const dem::Particles& p = world_.particles;
    double maxSpeed2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) maxSpeed2 = std::max(maxSpeed2, p.v[i].squaredNorm());
    maxSpeed2 = world_.maxOverRanks(maxSpeed2);
    dem::Energies e = world_.energies();
    e.translational = world_.sumOverRanks(e.translational);
    e.rotational = world_.sumOverRanks(e.rotational);

    Info<< "Step " << step << "  t = " << world_.time() << " s  ("
        << label(100*fraction) << "%)  elapsed " << label(elapsed + 0.5) << " s  ETA "
        << label(eta + 0.5) << " s  KE = " << e.translational + e.rotational
        << " J  max|U| = " << std::sqrt(maxSpeed2) << " m/s  lists built "
        << label(world_.neighbours().builds()) << nl;
}

} // End namespace demIO
} // End namespace Foam
