/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::particleTets

Description
    The tetrahedron of each particle centre in OpenFOAM's cellPoint
    interpolation (cellPointWeight: the cell's tet decomposition, the first
    tet that holds the point, else the nearest), remembered by particle id.
    A centre still in its tet (the same inside test) is not searched again:
    cellPointWeight's search allocated the cell's tet list for every ball at
    every fluid step and was a fifth of a fluid update. The interpolated
    values are cellPointWeight's (a point on a face shared by two tets may
    take the other one, the interpolant is continuous there).

SourceFiles
    particleTets.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_particleTets_H
#define poroDem_particleTets_H

#include "fvMesh.H"
#include "tetIndices.H"
#include "barycentric.H"
#include "interpolationCellPoint.H"

#include "dem/HeldById.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class particleTets
{
    const fvMesh& mesh_;
    dem::IdOrder order_;
    std::vector<tetIndices> tets_;

    //- cellPointWeight's inside test of the barycentric coordinates
    bool inside(const tetIndices& t, const point& x, barycentric& w) const;
    //- cellPointWeight::findTetrahedron
    void find(const point& x, label celli, tetIndices& t, barycentric& w) const;

public:

    explicit particleTets(const fvMesh& mesh) : mesh_(mesh) {}

    //- Follow the particles' ids (before tetOf)
    void sync(const std::vector<dem::ParticleId>& ids);

    //- Particle i's tet (centre x in cell celli) and its coordinates there
    const tetIndices& tetOf(std::size_t i, const point& x, label celli, barycentric& w);

    //- cellPointWeight's value of a cellPoint interpolation at particle i
    template<class Type>
    Type interpolate
    (
        const interpolationCellPoint<Type>& interp,
        std::size_t i,
        const point& x,
        label celli
    )
    {
        barycentric w;
        const tetIndices& t = tetOf(i, x, celli, w);
        return interp.interpolate(w, t);
    }
};

} // End namespace poroDem
} // End namespace Foam

#endif
