/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::particleTets

Description
    The tetrahedron of each particle centre in OpenFOAM's cellPoint
    interpolation (cellPointWeight: the cell's tet decomposition, the first
    tet that holds the point, else the nearest), remembered by particle id
    with the inverse of its edge matrix. A centre still in its tet (the
    same inside test) is neither searched nor located again: its
    barycentric coordinates are one matrix product, the same arithmetic as
    tetrahedron::pointToBarycentric. cellPointWeight's search allocated the
    cell's tet list for every ball at every fluid step and was a fifth of a
    fluid update. A point on a face shared by two tets may keep the other
    one (the interpolant is continuous there). reset() when the mesh moved.

SourceFiles
    particleTets.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_particleTets_H
#define poroDem_particleTets_H

#include "fvMesh.H"
#include "tetIndices.H"
#include "triFace.H"
#include "barycentric.H"
#include "tensor.H"

#include "dem/HeldById.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class particleTets
{
public:

    //- A tet with what its barycentric coordinates need
    struct cachedTet
    {
        tetIndices tet;
        triFace tri;                //!< its face triangle's points (tetIndices::faceTriIs)
        point d = Zero;             //!< the tet's fourth point
        tensor inverse = Zero;      //!< inv of the edge matrix (a - d, b - d, c - d)
        //- cellPointWeight's determinant test passed (else: not reused)
        bool usable = false;
    };

private:

    const fvMesh& mesh_;
    dem::HeldById<cachedTet> tets_;

    //- The cached tet of t.tet (its points now)
    void cache(cachedTet& t) const;
    //- Barycentric coordinates in t (false: the determinant test failed)
    static bool coordinates(const cachedTet& t, const point& x, barycentric& w);
    //- cellPointWeight's inside test
    static bool inside(const barycentric& w);
    //- cellPointWeight::findTetrahedron
    void find(const point& x, label celli, cachedTet& t, barycentric& w) const;

public:

    explicit particleTets(const fvMesh& mesh) : mesh_(mesh) {}

    //- Follow the particles' ids
    void sync(const std::vector<dem::ParticleId>& ids) { tets_.sync(ids); }

    //- Forget every tet (the mesh moved)
    void reset() { tets_.reset(); }

    //- Particle i's centre x is still in its tet: w its coordinates there
    bool holds(std::size_t i, const point& x, barycentric& w) const;

    //- Particle i's tet in cell celli (searched) and x's coordinates there
    void locate(std::size_t i, const point& x, label celli, barycentric& w);

    //- Particle i's tet (after holds() or locate())
    const tetIndices& tet(std::size_t i) const { return tets_[i].tet; }

    //- Its face triangle's points (found once per tet, not per interpolation)
    const triFace& tri(std::size_t i) const { return tets_[i].tri; }
};

} // End namespace poroDem
} // End namespace Foam

#endif
