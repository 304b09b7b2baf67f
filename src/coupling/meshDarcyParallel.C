// meshDarcyCoupling in a parallel run (doc/parallel.md, "meshDarcy in
// parallel"): what it refuses, the balls each part of the mesh maps
// (meshParticleView), and the pressure at the balls for the cloud.
#include "meshDarcyCoupling.H"
#include "meshFramePositions.H"

namespace Foam
{
namespace poroDem
{

void meshDarcyCoupling::checkParallel(const dictionary& coeffs) const
{
    // What the parallel deposit and forces do (doc/parallel.md); the rest
    // is refused, naming the entry
    auto refuse = [&](const std::string& what)
    {
        FatalIOErrorInFunction(coeffs)
            << "couplingModel meshDarcy with " << what.c_str() << " (" << coeffs.name()
            << ") runs serial only in this version: in parallel, mapping kernel with"
            << " pressureInterpolation cellPoint or cell, sourceParticles all, in a triaxial"
            << " cell (doc/parallel.md)" << exit(FatalIOError);
    };
    if (!cell_) refuse("a static scene (no triaxialCell)");
    if (map_.method() != particleMeshMap::mappingMethod::kernel)
    {
        refuse("mapping " + particleMeshMap::mappingMethodNames[map_.method()]);
    }
    const particleMeshMap::interpolationMethod i = map_.pressureInterpolation();
    if (i != particleMeshMap::interpolationMethod::cellPoint && i != particleMeshMap::interpolationMethod::cell)
    {
        refuse("pressureInterpolation " + particleMeshMap::interpolationMethodNames[i]);
    }
    if (storage_.skeletonSource()) refuse("sourceParticles skeleton");
}


scalar meshDarcyCoupling::globalMaxRadius(const dem::Particles& P)
{
    scalar rMax = 0;
    for (std::size_t i = 0; i < P.size(); ++i) rMax = max(rMax, P.radius[i]);
    return returnReduce(rMax, maxOp<scalar>());
}


const dem::Particles& meshDarcyCoupling::mapped(const dem::World& world, scalar reach)
{
    if (!view_) return world.particles;
    if (reach < 0)
    {
        // A ball reaches the cells within max(H_c, 2.41 r) of it in the
        // kernel's frame (the blockMesh's): here at most that over the
        // smallest scale of this frame to the blockMesh's
        const meshFrame toBlockMesh(motion_->referenceFrame());
        const vector& k = toBlockMesh.scale;
        const scalar rMax = globalMaxRadius(world.particles)*std::cbrt(k.x()*k.y()*k.z());
        reach = 1.01*max(cellSupport_, solidVolumeKernel::particleSupport*rMax)/cmptMin(k);
    }
    const auto t = timers_.time(tView_);
    view_->build(world.particles, reach);
    return view_->particles();
}


bool meshDarcyCoupling::particlePressure(const dem::Particles& particles, std::vector<double>& pp) const
{
    if (!active_) return false;
    if (view_)
    {
        // The pressure from the part of the mesh that holds each centre
        dem::Particles framed(particles);
        std::vector<dem::Vec3> store;
        meshFramePositions swap(framed, motion_->frame(), store);
        meshParticleView near(mesh_);
        near.build(framed, 2*globalMaxRadius(framed));
        std::vector<double> ppNear;
        map_.particlePressure(fluid_.p(), near.particles(), ppNear);
        std::vector<char> found(ppNear.size());
        for (std::size_t i = 0; i < found.size(); ++i) found[i] = map_.locator().centreCell(i) >= 0;
        near.toOwners(ppNear, found, 1, pp);
        return true;
    }
    if (motion_->frame().identity)
    {
        map_.particlePressure(fluid_.p(), particles, pp);
        return true;
    }
    dem::Particles framed(particles);
    std::vector<dem::Vec3> store;
    {
        meshFramePositions swap(framed, motion_->frame(), store);
        map_.particlePressure(fluid_.p(), framed, pp);
    }
    return true;
}


} // End namespace poroDem
} // End namespace Foam

// ************************************************************************* //
