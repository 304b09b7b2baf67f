/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::fluidLoads

Description
    meshDarcy's loads of the water on the particles and the walls, computed
    at each fluid step from p and held until the next one.

    - Particles: particleMeshMap::fluidForces (-V_p grad(p)/(1 - n) or
      buoyancy), held by id (heldParticleForces).
    - Walls: each load patch's force sum p_f Sf in wall.force and its
      compressive normal component (along the wall's normal into the
      specimen) in wall.normalForce. Triaxial cell: the patches bottom, top
      and cylinder load the cell's walls, scaled from the patch's area to
      the wall's (a uniform p adds exactly p to each wall stress). Static
      scene: each patch named after a plane wall loads that wall (no
      scaling: the patch is the wall's face of the box); patches without a
      wall and walls without a patch are listed in the log.

SourceFiles
    fluidLoads.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_fluidLoads_H
#define poroDem_fluidLoads_H

#include "fvMesh.H"
#include "volFields.H"

#include "heldParticleForces.H"
#include "particleMeshMap.H"
#include "meshParticleView.H"
#include "meshStretch.H"

#include "dem/World.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class fluidLoads
{
public:

    //- A wall's load: force and compressive normal force
    struct wallLoad { dem::Vec3 force = dem::Vec3::Zero(); double normal = 0; };

private:

    const fvMesh& mesh_;
    const lab::TriaxialCell* cell_;
    //- The patches that load walls and the walls' indices in world.walls
    labelList patches_;
    std::vector<std::size_t> walls_;
    std::vector<wallLoad> loads_;
    heldParticleForces particleForces_;
    std::vector<dem::Vec3> scratch_;
    //- The mesh's frame: a scene's patches lag the walls' areas
    meshFrame frame_;

    //- Scene: match patches to plane walls by name
    void matchSceneWalls(const dem::World& world);

public:

    //- Triaxial cell (patches bottom, top, cylinder), or cell null: a
    //  static scene (patches named like plane walls)
    fluidLoads(const fvMesh& mesh, const dem::World& world, const lab::TriaxialCell* cell);

    //- The loads of the current p (its gradient gradP = fvc::grad(p))
    //  and porosity. A parallel run (view: the particles this part of the
    //  mesh needs): the walls' loads summed over the ranks; each ball's
    //  force from the rank whose cells hold its centre, held by its owner
    //  and by the ranks holding it as a ghost (it may migrate there before
    //  the next fluid step)
    void compute
    (
        const dem::World& world,
        const particleMeshMap& map,
        const volScalarField& p,
        const volVectorField& gradP,
        const volScalarField& porosity,
        const meshParticleView* view = nullptr
    );

    //- The mesh lags the walls (meshStretch::frame)
    void setFrame(const meshFrame& f) { frame_ = f; }

    //- The held loads added to the particles' and walls' forces (parallel:
    //  the walls' on the master only, the reduction point sums them)
    void addTo(dem::World& world);

    const labelList& patches() const { return patches_; }
    const std::vector<std::size_t>& walls() const { return walls_; }
    const std::vector<wallLoad>& loads() const { return loads_; }
    const heldParticleForces& particleForces() const { return particleForces_; }

    //- Restart: the loads as written
    void restore(std::vector<wallLoad> loads, std::vector<dem::ParticleId> ids, std::vector<dem::Vec3> forces);
};

} // End namespace poroDem
} // End namespace Foam

#endif
