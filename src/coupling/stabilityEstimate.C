#include "stabilityEstimate.H"

#include "particleMeshMap.H"
#include "surfaceFields.H"

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace poroDem
{

stabilityEstimate::stabilityEstimate(const fvMesh& mesh, const dictionary& mapDict)
:
    mesh_(mesh),
    mapDict_(mapDict)
{}


std::vector<stabilityEstimate::probeBall> stabilityEstimate::probeBalls(const dem::Particles& P)
{
    std::vector<probeBall> balls;
    if (!Pstream::parRun())
    {
        // Up to 32 at equal strides of the storage order
        const std::size_t nProbe = std::min<std::size_t>(P.size(), 32);
        if (nProbe == 0) return balls;
        const std::size_t stride = P.size()/nProbe;
        for (std::size_t k = 0; k < nProbe; ++k)
        {
            const std::size_t i = k*stride;
            balls.push_back({P.x[i], P.radius[i], P.density[i], P.mass[i]});
        }
        return balls;
    }
    // Parallel: at equal strides of the ids of all ranks (the same balls on
    // every rank, whatever the decomposition), their data from the owners
    List<scalarList> ids(Pstream::nProcs());
    ids[Pstream::myProcNo()].setSize(label(P.size()));
    for (std::size_t i = 0; i < P.size(); ++i) ids[Pstream::myProcNo()][label(i)] = scalar(P.id[i]);
    Pstream::gatherList(ids);
    Pstream::scatterList(ids);
    std::vector<dem::ParticleId> all;
    for (const scalarList& l : ids) for (const scalar v : l) all.push_back(dem::ParticleId(v));
    std::sort(all.begin(), all.end());
    const std::size_t nProbe = std::min<std::size_t>(all.size(), 32);
    if (nProbe == 0) return balls;
    const std::size_t stride = all.size()/nProbe;
    scalarField data(label(6*nProbe), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const auto it = std::lower_bound(all.begin(), all.end(), P.id[i]);
        const std::size_t j = std::size_t(it - all.begin());
        if (j % stride != 0 || j/stride >= nProbe) continue;
        scalar* d = data.data() + 6*(j/stride);
        d[0] = P.x[i].x(); d[1] = P.x[i].y(); d[2] = P.x[i].z();
        d[3] = P.radius[i]; d[4] = P.density[i]; d[5] = P.mass[i];
    }
    reduce(data, sumOp<scalarField>());
    for (std::size_t k = 0; k < nProbe; ++k)
    {
        const scalar* d = data.cdata() + 6*k;
        balls.push_back({dem::Vec3(d[0], d[1], d[2]), d[3], d[4], d[5]});
    }
    return balls;
}


fluidStiffness stabilityEstimate::stiffness(const dem::World& world, const darcyPressure& fluid) const
{
    fluidStiffness s(contactStiffness(world));

    const dem::Particles& P = world.particles;
    const bool parallel = Pstream::parRun();
    if (!parallel && P.empty()) return s;
    const scalar Kf = fluid.fluidBulkModulus();
    const scalarField& V = mesh_.V().field();
    const scalarField& n = fluid.porosity().primitiveField();

    // Cell mode: neighbouring cells' solid moving against each other, a
    // mode only where the cell cannot drain within it: its pressure relaxes
    // to the neighbours in t_c = h^2/c_v (c_v = k Kf/(rhoW g n)); with
    // omega t_c < 1 the water leaves the cell before the solid swings back
    // (overdamped, no spring at the cell's scale). Measured at Kf 2.1e9 Pa,
    // k 1e-3 m/s (omega t_c 0.15): the DEM step of the dry specimen (6e-6 s,
    // 3.8x the undrained cell mode's limit) holds sigma3 to 0.005 % and
    // keeps u within 1.5 % of constantVolume (doc/meshDarcy.md, "Real water").
    const scalar D = fluid.conductivity();
    scalar rhoS = P.empty() ? 0 : *std::max_element(P.density.begin(), P.density.begin() + P.size());
    if (parallel) reduce(rhoS, maxOp<scalar>());
    const cellList& cf = mesh_.cells();
    const scalarField& magSf = mesh_.magSf().primitiveField();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    forAll(V, celli)
    {
        scalar aMax = 0;
        for (const label f : cf[celli])
        {
            if (mesh_.isInternalFace(f)) aMax = max(aMax, magSf[f]);
            else
            {
                const label patchi = pbm.whichPatch(f);
                aMax = max(aMax, mesh_.magSf().boundaryField()[patchi][f - pbm[patchi].start()]);
            }
        }
        const scalar h = V[celli]/aMax;
        const scalar omega = 2*std::sqrt(Kf/(n[celli]*rhoS))/h;
        const scalar tc = sqr(h)*n[celli]/max(D*Kf, VSMALL);
        s.drainedCellOmega = max(s.drainedCellOmega, omega);
        if (omega*tc >= 1) s.cellOmega = max(s.cellOmega, omega);
    }
    if (parallel)
    {
        reduce(s.drainedCellOmega, maxOp<scalar>());
        reduce(s.cellOmega, maxOp<scalar>());
    }

    // One ball displaced by +-delta along x, y, z: the solid it moves across
    // faces raises p by Kf dVs/(n V) and the pressure pushes it back.
    const std::vector<probeBall> balls(probeBalls(P));
    if (balls.empty()) return s;
    particleMeshMap probe(mesh_, mapDict_);
    if (parallel)
    {
        // Every rank probes the same ball: its copies are the ranks
        probe.setParallel([](std::vector<double>& v)
        {
            scalarField f(label(v.size()));
            std::copy(v.begin(), v.end(), f.begin());
            reduce(f, sumOp<scalarField>());
            std::copy(f.begin(), f.end(), v.begin());
        });
    }
    volScalarField dp("meshDarcyProbe", fluid.p());
    dem::Particles one;
    one.add(balls[0].x, balls[0].radius, balls[0].density);
    scalarField VsPlus, VsMinus;
    std::vector<dem::Vec3> F;
    for (const probeBall& b : balls)
    {
        one.x[0] = b.x;
        one.setRadius(0, b.radius);
        const scalar delta = 0.2*b.radius;
        scalar kMax = 0;
        for (direction d = 0; d < 3; ++d)
        {
            dem::Vec3 e = dem::Vec3::Zero();
            e[d] = 1;
            one.x[0] = b.x + delta*e;
            probe.solidVolume(one, VsPlus);
            one.x[0] = b.x - delta*e;
            probe.solidVolume(one, VsMinus);
            one.x[0] = b.x;
            // per unit displacement
            dp.primitiveFieldRef() = Kf*(VsPlus - VsMinus)/(2*delta*n*V);
            dp.correctBoundaryConditions();
            probe.fluidForces(dp, fluid.porosity(), one, F);
            scalar f = -F[0][d];
            if (parallel)
            {
                // The rank whose cells hold the centre (both, on a face)
                scalar found = probe.locator().centreCell(0) >= 0 ? 1 : 0;
                if (!(found > 0)) f = 0;
                reduce(f, sumOp<scalar>());
                reduce(found, sumOp<scalar>());
                f /= max(found, scalar(1));
            }
            kMax = max(kMax, f);
        }
        s.particleStiffness = max(s.particleStiffness, kMax);
        s.particleOmega = max(s.particleOmega, std::sqrt(kMax/b.mass));
        ++s.sampled;
    }
    return s;
}

} // End namespace poroDem
} // End namespace Foam
