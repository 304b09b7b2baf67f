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


fluidStiffness stabilityEstimate::stiffness(const dem::World& world, const darcyPressure& fluid) const
{
    fluidStiffness s(contactStiffness(world));

    const dem::Particles& P = world.particles;
    if (P.empty()) return s;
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
    const scalar rhoS = *std::max_element(P.density.begin(), P.density.end());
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

    // One ball displaced by +-delta along x, y, z: the solid it moves across
    // faces raises p by Kf dVs/(n V) and the pressure pushes it back.
    particleMeshMap probe(mesh_, mapDict_);
    volScalarField dp("meshDarcyProbe", fluid.p());
    dem::Particles one;
    one.add(P.x[0], P.radius[0], P.density[0]);
    const std::size_t nProbe = std::min<std::size_t>(P.size(), 32);
    const std::size_t stride = P.size()/nProbe;
    scalarField VsPlus, VsMinus;
    std::vector<dem::Vec3> F;
    for (std::size_t k = 0; k < nProbe; ++k)
    {
        const std::size_t i = k*stride;
        one.x[0] = P.x[i];
        one.setRadius(0, P.radius[i]);
        const scalar delta = 0.2*P.radius[i];
        scalar kMax = 0;
        for (direction d = 0; d < 3; ++d)
        {
            dem::Vec3 e = dem::Vec3::Zero();
            e[d] = 1;
            one.x[0] = P.x[i] + delta*e;
            probe.solidVolume(one, VsPlus);
            one.x[0] = P.x[i] - delta*e;
            probe.solidVolume(one, VsMinus);
            one.x[0] = P.x[i];
            // per unit displacement
            dp.primitiveFieldRef() = Kf*(VsPlus - VsMinus)/(2*delta*n*V);
            dp.correctBoundaryConditions();
            probe.fluidForces(dp, fluid.porosity(), one, F);
            kMax = max(kMax, -F[0][d]);
        }
        s.particleStiffness = max(s.particleStiffness, kMax);
        s.particleOmega = max(s.particleOmega, std::sqrt(kMax/P.mass[i]));
        ++s.sampled;
    }
    return s;
}

} // End namespace poroDem
} // End namespace Foam
