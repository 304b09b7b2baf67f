/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::meshParticleView

Description
    A parallel meshDarcy run (issue 20): the particles this rank's part of
    the mesh needs, whichever rank owns them. The DEM's boxes and
    decomposePar's mesh parts split the same specimen in the same layout
    but need not coincide (and the mesh moves), so every fluid step each
    owner sends its particles to every rank whose part of the mesh (its
    points' bounding box) lies within `reach` of the centre: the kernel's
    support, so that a ball next to a processor boundary deposits into the
    neighbour's cells too. The view holds them in rank order and, from
    each rank, in its storage order (the DEM's spatial sort: neighbouring
    balls map to neighbouring cells one after the other).
    - sumOverCopies: per view particle, the sum over all ranks holding it
      (the kernel's normalisation over cells of several ranks), summed by
      the owner in rank order and sent back: the same bits on every rank.
    - toOwners: per view particle values of the ranks that found its centre
      in their cells (the force, the pressure at the centre) back to the
      owner, which keeps the first in rank order; a particle no rank found
      is outside the mesh: FatalError naming it.
    Every call is collective. Serial runs do not use it.

SourceFiles
    meshParticleView.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshParticleView_H
#define poroDem_meshParticleView_H

#include "fvMesh.H"
#include "dem/Particles.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class meshParticleView
{
    const fvMesh& mesh_;

    dem::Particles particles_;

    //- By rank: the owned indices sent there (in message order), and the
    //  view indices received from there (in message order)
    std::vector<std::vector<std::size_t>> sentIndex_, receivedIndex_;

    //- Owned particles of the last build (their ids, for the error)
    std::vector<dem::ParticleId> ownedIds_;

    //- By rank: the ids received from there (in message order) at the
    //  last build; the same again: positions and velocities updated in
    //  place (no sort, no new particle set)
    std::vector<std::vector<dem::ParticleId>> receivedIds_;

    label halo_ = 0;

public:

    explicit meshParticleView(const fvMesh& mesh);

    //- The owned particles of `owned` (indices 0..size()-1, positions in
    //  the mesh's frame) within `reach` of each rank's part of the mesh
    void build(const dem::Particles& owned, scalar reach);

    const dem::Particles& particles() const { return particles_; }

    //- View particles owned by another rank (the halo and the particles
    //  the two decompositions place differently), at the last build
    label foreign() const { return halo_; }

    //- v[i*width .. (i+1)*width) of view particle i replaced by its sum
    //  over every rank's copy
    void sumOverCopies(std::vector<double>& v, std::size_t width) const;

    //- values (width per view particle) where found[i] to the owners:
    //  owned[j*width ..) for owned particle j of the last build
    void toOwners
    (
        const std::vector<double>& values,
        const std::vector<char>& found,
        std::size_t width,
        std::vector<double>& owned
    ) const;
};

} // End namespace poroDem
} // End namespace Foam

#endif

// ************************************************************************* //
