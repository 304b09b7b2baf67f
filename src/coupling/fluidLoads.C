#include "fluidLoads.H"
#include "demVectors.H"

#include "surfaceFields.H"
#include "mathematicalConstants.H"

#include <utility>

namespace Foam
{
namespace poroDem
{

namespace
{
label patchOf(const fvMesh& mesh, const word& name)
{
    const label i = mesh.boundaryMesh().findPatchID(name);
    if (i < 0)
    {
        FatalErrorInFunction
            << "couplingModel meshDarcy: the mesh has no patch '" << name
            << "' (the wall of the triaxialCell behind it); patches are "
            << mesh.boundaryMesh().names() << nl
            << "Name the patches bottom, top and cylinder in system/blockMeshDict"
            << exit(FatalError);
    }
    return i;
}
}


fluidLoads::fluidLoads(const fvMesh& mesh, const dem::World& world, const lab::TriaxialCell* cell)
:
    mesh_(mesh),
    cell_(cell)
{
    if (!cell_)
    {
        matchSceneWalls(world);
        return;
    }
    for (const char* name : {"bottom", "top", "cylinder"})
    {
        patches_.append(patchOf(mesh, name));
    }
    for (const dem::Wall* w : {static_cast<const dem::Wall*>(&cell->bottom()),
                               static_cast<const dem::Wall*>(&cell->top()),
                               static_cast<const dem::Wall*>(&cell->cylinder())})
    {
        for (std::size_t i = 0; i < world.walls.size(); ++i)
        {
            if (world.walls[i].get() == w) walls_.push_back(i);
        }
    }
    loads_.resize(3);
}


void fluidLoads::matchSceneWalls(const dem::World& world)
{
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    wordList unmatched;
    for (std::size_t i = 0; i < world.walls.size(); ++i)
    {
        const dem::Wall& w = *world.walls[i];
        const label patchi = pbm.findPatchID(w.name());
        if (patchi < 0)
        {
            unmatched.append(w.name());
            continue;
        }
        if (!dynamic_cast<const dem::PlaneWall*>(&w))
        {
            FatalErrorInFunction
                << "couplingModel meshDarcy in a static scene: wall '" << w.name()
                << "' of demProperties (type " << w.type() << ") has a patch of the same"
                << " name, but only plane walls are coupled to patches" << exit(FatalError);
        }
        patches_.append(patchi);
        walls_.push_back(i);
    }
    loads_.resize(walls_.size());
    wordList noWall;
    for (const polyPatch& pp : pbm)
    {
        if (!patches_.found(pp.index())) noWall.append(pp.name());
    }
    Info<< "meshDarcy: patches loading the walls of the same name:";
    for (const label patchi : patches_) Info<< ' ' << pbm[patchi].name();
    Info<< nl;
    if (!noWall.empty()) Info<< "meshDarcy: patches without a wall " << noWall << nl;
    if (!unmatched.empty())
    {
        Info<< "meshDarcy: walls without a patch (the water does not push on them) " << unmatched << nl;
    }
}


void fluidLoads::compute
(
    const dem::World& world,
    const particleMeshMap& map,
    const volScalarField& p,
    const volVectorField& gradP,
    const volScalarField& porosity,
    const meshParticleView* view
)
{
    forAll(patches_, w)
    {
        const label patchi = patches_[w];
        const dem::Wall* wall = world.walls[walls_[w]].get();
        loads_[w].force = demIO::toVec3(particleMeshMap::patchForce(p, patchi));
        // Compressive normal component: along the wall's normal into the specimen
        const vectorField& Sf = mesh_.Sf().boundaryField()[patchi];
        const vectorField& Cf = mesh_.Cf().boundaryField()[patchi];
        const scalarField& pf = p.boundaryField()[patchi];
        double normal = 0;
        forAll(Sf, f)
        {
            const dem::Vec3 nIn = wall->closestPoint(demIO::toVec3(Cf[f])).normal;
            normal -= pf[f]*demIO::toVec3(Sf[f]).dot(nIn);
        }
        reduce(normal, sumOp<scalar>());
        if (!cell_)
        {
            // Scene: the patch is the wall's face of the box, normal to an
            // axis d; a lagging mesh's face has area (cell's)/(V ratio s_d)
            scalar areaRatio = 1;
            if (!frame_.identity)
            {
                const vector n(demIO::toVector(static_cast<const dem::PlaneWall&>(*wall).normal()));
                const direction d = mag(n.x()) > 0.5 ? 0 : mag(n.y()) > 0.5 ? 1 : 2;
                areaRatio = frame_.volumeRatio()*frame_.scale[d];
                loads_[w].force *= areaRatio;
            }
            loads_[w].normal = normal*areaRatio;
            continue;
        }
        // The patch is a polygon (plates) or prism (cylinder) of the
        // cell's volume: scale its load to the wall's true area, so that a
        // uniform p adds exactly p to each wall stress.
        const scalar R = cell_->radius(), H = cell_->height();
        const scalar area = w < 2 ? constant::mathematical::pi*R*R : constant::mathematical::twoPi*R*H;
        const scalar patchArea = gSum(mesh_.magSf().boundaryField()[patchi]);
        loads_[w].force *= area/patchArea;
        loads_[w].normal = normal*area/patchArea;
    }
    if (!view)
    {
        map.fluidForces(p, gradP, porosity, world.particles, scratch_);
        particleForces_.hold(scratch_, world.particles.id);
        return;
    }
    const dem::Particles& P = view->particles();
    map.fluidForces(p, gradP, porosity, P, scratch_);
    std::vector<double> values(3*P.size());
    std::vector<char> found(P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        found[i] = map.locator().centreCell(i) >= 0;
        for (direction d = 0; d < 3; ++d) values[3*i + d] = scratch_[i][d];
    }
    std::vector<double> owned, ghosts;
    view->toOwners(values, found, 3, owned);
    world.communicator()->ownersToGhosts(world, 3, owned, ghosts);
    const std::size_t n = world.particles.size();
    scratch_.resize(n + ghosts.size()/3);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = dem::Vec3(owned[3*i], owned[3*i + 1], owned[3*i + 2]);
    for (std::size_t k = 0; k < ghosts.size()/3; ++k)
    {
        scratch_[n + k] = dem::Vec3(ghosts[3*k], ghosts[3*k + 1], ghosts[3*k + 2]);
    }
    particleForces_.hold(scratch_, world.particles.id);
}


void fluidLoads::addTo(dem::World& world)
{
    particleForces_.addTo(world.particles);
    // (parallel: every rank holds the whole loads; the reduction point sums
    // the walls' forces over the ranks)
    if (!Pstream::master()) return;
    forAll(patches_, w)
    {
        dem::Wall& wall = *world.walls[walls_[w]];
        wall.force += loads_[w].force;
        wall.normalForce += loads_[w].normal;
        wall.externalNormalForce += loads_[w].normal;
    }
}


void fluidLoads::restore
(
    std::vector<wallLoad> loads,
    std::vector<dem::ParticleId> ids,
    std::vector<dem::Vec3> forces
)
{
    loads_ = std::move(loads);
    particleForces_.restore(std::move(ids), std::move(forces));
}

} // End namespace poroDem
} // End namespace Foam
