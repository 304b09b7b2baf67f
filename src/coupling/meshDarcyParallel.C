// meshDarcyCoupling in a parallel run (doc/parallel.md, "meshDarcy in
// parallel"): what it refuses, the balls each part of the mesh maps
// (meshParticleView), the pressure at the balls for the cloud and the
// particle forces of the restart state.
#include "meshDarcyCoupling.H"
#include "meshFramePositions.H"

#include <map>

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


const labelList& meshDarcyCoupling::cellAddressing() const
{
    if (!cellAddressing_)
    {
        // written by decomposePar beside the processor's mesh
        cellAddressing_.reset(new labelIOList(IOobject("cellProcAddressing", mesh_.facesInstance(),
                                                       polyMesh::meshSubDir, mesh_, IOobject::MUST_READ,
                                                       IOobject::NO_WRITE, false)));
        if (cellAddressing_->size() != mesh_.nCells())
        {
            FatalErrorInFunction
                << cellAddressing_->objectPath() << " has " << cellAddressing_->size() << " entries, the mesh "
                << mesh_.nCells() << " cells: decompose the case again (decomposePar -force)" << exit(FatalError);
        }
    }
    return *cellAddressing_;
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


void meshDarcyCoupling::gatherParticleForces
(
    std::vector<dem::ParticleId>& ids,
    std::vector<dem::Vec3>& forces
) const
{
    // Each rank holds the forces of its owned balls and ghosts of the last
    // fluid step (the ghosts' are the owners' bits); the continued run may
    // own other balls than this one, so every rank writes the whole set.
    const std::vector<dem::ParticleId>& heldIds = loads_.particleForces().ids();
    const std::vector<dem::Vec3>& held = loads_.particleForces().forces();
    List<scalarList> all(Pstream::nProcs());
    scalarList& mine = all[Pstream::myProcNo()];
    mine.setSize(4*label(held.size()));
    for (std::size_t i = 0; i < held.size(); ++i)
    {
        mine[4*i] = scalar(heldIds[i]);     // (ids < 2^53: exact)
        for (direction d = 0; d < 3; ++d) mine[4*i + 1 + d] = held[i][d];
    }
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    std::map<dem::ParticleId, dem::Vec3> byId;
    for (const scalarList& r : all)
    {
        for (label k = 0; k + 3 < r.size(); k += 4)
        {
            byId.emplace(dem::ParticleId(r[k]), dem::Vec3(r[k + 1], r[k + 2], r[k + 3]));
        }
    }
    ids.clear();
    forces.clear();
    for (const auto& f : byId)
    {
        ids.push_back(f.first);
        forces.push_back(f.second);
    }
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
