#include "storageSource.H"

namespace Foam
{
namespace poroDem
{

namespace
{
const wordList sourceParticlesNames{"all", "skeleton"};

// sourceParticles: all (default) or skeleton; an unknown name lists the valid ones
word readSourceParticles(const dictionary& coeffs)
{
    const word source(coeffs.getOrDefault<word>("sourceParticles", "all"));
    if (!sourceParticlesNames.found(source))
    {
        FatalIOErrorInFunction(coeffs)
            << "Unknown sourceParticles '" << source << "' in " << coeffs.name() << nl
            << "Valid sourceParticles are " << sourceParticlesNames << exit(FatalIOError);
    }
    return source;
}
}


storageSource::storageSource(const fvMesh& mesh, particleMeshMap& map, const dictionary& coeffs)
:
    mesh_(mesh),
    map_(map),
    minPorosity_(coeffs.getOrDefault<scalar>("minPorosity", 0.01)),
    solidAdvection_(coeffs.getOrDefault<bool>("solidAdvection", false)),
    skeletonSource_(readSourceParticles(coeffs) == "skeleton"),
    skeleton_(coeffs),
    V_(mesh.V().field())
{
    if (!(minPorosity_ > 0 && minPorosity_ < 1))
    {
        FatalIOErrorInFunction(coeffs)
            << "minPorosity " << minPorosity_ << " in " << coeffs.name()
            << " must lie in (0, 1)" << exit(FatalIOError);
    }
    if (skeletonSource_)
    {
        Info<< "meshDarcy: sourceParticles skeleton: the storage source from the displacements of"
            << " the balls with >= " << skeleton_.minContacts() << " contacts (rattlers follow the"
            << " skeleton around them)" << nl;
    }
}


void storageSource::setCellVolumes(const scalarField& V)
{
    V_ = V;
}


void storageSource::setVoid(const scalarField& Vvoid)
{
    Vvoid_ = Vvoid;
    voidVolume_ = gSum(Vvoid_);
}


void storageSource::mapSolid(const dem::Particles& particles, scalarField& Vvoid)
{
    map_.solidVolume(particles, Vs_);
    Vvoid = V_ - Vs_;
}


void storageSource::start(const dem::World& world, const dem::Particles* mapped)
{
    scalarField Vvoid;
    mapSolid(mapped ? *mapped : world.particles, Vvoid);
    setVoid(Vvoid);
    if (skeletonSource_) skeleton_.start(world, map_, Vs_);
}


void storageSource::step
(
    const dem::World& world,
    const scalar dtf,
    const volScalarField& p,
    const scalar Kf,
    volScalarField& epsDot,
    const dem::Particles* mapped
)
{
    const scalarField VsOld(Vs_);
    scalarField Vvoid;
    mapSolid(mapped ? *mapped : world.particles, Vvoid);
    const scalarField& V = V_;
    scalarField dVvoid(Vvoid - Vvoid_);
    scalarField dVs(Vs_ - VsOld);
    if (skeletonSource_)
    {
        // dVvoid = dV - dVs with the skeleton's dVs instead of all balls'
        const tmp<scalarField> tdVs(skeleton_.solidChange(world, map_, mesh_, Vs_, dVs));
        dVvoid += dVs - tdVs();
        dVs = tdVs;
    }
    if (solidAdvection_)
    {
        // The water the solid carries across the faces of the (affinely
        // moving) cells when the skeleton does not deform like the mesh:
        // with the solid's volume balance dVs = -sum (1 - n)(v_s - v_mesh).S dt
        // it is sum n (v_s - v_mesh).S dt = -n/(1 - n) dVs. Without it a cell
        // whose skeleton is at rest but whose faces move loses n dV_face of
        // void, i.e. the source follows the mesh's mean strain, not the
        // skeleton's local one (1D consolidation decays ~2.6x too fast).
        // Off by default: it multiplies the mapping noise by n/(1 - n) (up
        // to 9), which with `deposit cell` collapses the undrained triaxial
        // tutorial (doc/meshDarcy.md).
        // Internal faces cancel and no solid crosses the walls: the net is
        // removed so that the closed specimen's water balance stays exact.
        const scalarField n(min(max(Vvoid/V, scalar(0)), scalar(0.9)));
        scalarField advected(-n/(1 - n)*dVs);
        advected -= V*gSum(advected)/gSum(V);
        dVvoid += advected;
    }
    // Mass of water in a cell ~ Vvoid (1 + p/Kf): with the factor
    // (1 + p_old/Kf) on the void change, the implicit storage step conserves
    // sum Vvoid (1 + p/Kf) exactly (impermeable walls), not only to first
    // order; without it sum p_old dVvoid pumps p up in a deforming specimen.
    epsDot.primitiveFieldRef() = dVvoid*(1 + p.primitiveField()/Kf)/(dtf*V);
    epsDot.correctBoundaryConditions();
    setVoid(Vvoid);
}


void storageSource::setPorosity(volScalarField& n, const scalarField& Vvoid) const
{
    n.primitiveFieldRef() = max(min(Vvoid/V_, scalar(1)), minPorosity_);
    n.correctBoundaryConditions();
}


void storageSource::restore(const scalarField& Vvoid, const scalarField& Vs)
{
    setVoid(Vvoid);
    Vs_ = Vs;
}

} // End namespace poroDem
} // End namespace Foam
