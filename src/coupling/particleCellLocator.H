/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::particleCellLocator

Description
    Cell location of the particle-mesh map (particleMeshMap): the cell of
    every particle centre, and of any point from a seed cell.

    Incremental: the cell of every centre is remembered (dem::HeldById,
    keyed by particle id, so reordering is harmless) and the next search
    walks from it across faces (face-plane test); the octree of meshSearch
    (CELL_TETS) is only the fallback for new particles or failed walks, and
    is rebuilt when the mesh points have moved (checked once per
    beginSearch()). Walks longer than max(100, 4 nCells^(1/3)) steps fall
    back to the octree. Serial only.

    The search counters (searchStatistics) are shared with the solid-volume
    mapping, which counts its sample searches here too.

SourceFiles
    particleCellLocator.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_particleCellLocator_H
#define poroDem_particleCellLocator_H

#include "fvMesh.H"
#include "autoPtr.H"
#include "meshSearch.H"

#include "particleTets.H"
#include "boundBox.H"
#include "interpolationCellPoint.H"

#include "dem/HeldById.hpp"
#include "dem/Particles.hpp"

namespace Foam
{
namespace poroDem
{

class particleCellLocator
{
public:

    //- Counters of the cell searches since the last resetStatistics()
    struct searchStatistics
    {
        label centres = 0;          //!< centres located
        label wholeInCell = 0;      //!< spheres mapped in one go
        label samples = 0;          //!< sample points located
        label walkSteps = 0;        //!< face crossings of all walks
        label globalSearches = 0;   //!< octree searches (fallback)
        label outsideSamples = 0;   //!< samples outside the mesh
    };

private:

    const fvMesh& mesh_;

    //- Walks longer than this fall back to the octree
    label maxWalkSteps_;

    // Location hints (every use is re-verified)
    mutable dem::HeldById<label> centreCell_;
    //- The centre each hint was found for: the same position is in the same
    //  cell without a walk (the map and the forces of one fluid step)
    mutable dem::HeldById<dem::Vec3> centreAt_;
    //- The mesh points those were found on (moved: walk again), and their
    //  event (meshPointsEvent: unchanged, not moved)
    mutable pointField centrePoints_;
    mutable label centrePointsEvent_ = -1;
    //- Each centre's cellPoint tet and its coordinates there: a centre
    //  still in its tet is in its cell (no walk)
    mutable particleTets tets_;
    mutable dem::HeldById<barycentric> bary_;
    mutable label lastCell_;

    // Octree fallback, rebuilt when the points differ from treePoints_
    mutable autoPtr<meshSearch> search_;
    mutable pointField treePoints_;
    mutable label treePointsEvent_ = -1;
    mutable bool treeChecked_;

    mutable searchStatistics stats_;

    //- A parallel run's part of the mesh: a centre outside it is in
    //  another rank's part (centreCell -1), not an error
    bool partOfMesh_ = false;
    mutable boundBox partBounds_;

public:

    explicit particleCellLocator(const fvMesh& mesh);

    particleCellLocator(const particleCellLocator&) = delete;
    void operator=(const particleCellLocator&) = delete;

    const fvMesh& mesh() const { return mesh_; }

    //- Start of a public call of the map: the octree is checked against
    //  the mesh points again at its next use
    void beginSearch() const;

    //- Bring the centre hints in line with the particles' ids
    void sync(const dem::Particles& particles) const
    {
        centreCell_.sync(particles.id);
        centreAt_.sync(particles.id);
        tets_.sync(particles.id);
        bary_.sync(particles.id);
    }

    //- Walk from seed to the cell whose face planes contain pt.
    //  -1: left the mesh through a boundary face, -2: did not converge
    label walk(const point& pt, label seed) const;

    //- Octree search (CELL_TETS); -1 if outside the mesh
    label globalFind(const point& pt) const;

    //- Cell of particle i's centre (hint -> walk -> octree), after sync();
    //  FatalError naming the particle when it is outside the mesh (with
    //  setPartOfMesh: -1, another rank's part holds it or none does)
    label locateCentre(const dem::Particles& particles, std::size_t i) const;

    //- The mesh is this rank's part of a parallel run's
    void setPartOfMesh() { partOfMesh_ = true; }
    bool partOfMesh() const { return partOfMesh_; }

    //- beginSearch(), sync() and locateCentre() of every particle
    void locateAllCentres(const dem::Particles& particles) const;

    //- The cell of particle i's centre found last
    label centreCell(std::size_t i) const { return centreCell_[i]; }

    //- interpolationCellPoint with its point values at hand, so that the
    //  located tets' point labels are used without tetIndices::faceTriIs
    template<class Type>
    class cellPointValues
    :
        public interpolationCellPoint<Type>
    {
    public:
        using interpolationCellPoint<Type>::interpolationCellPoint;
        const GeometricField<Type, pointPatchField, pointMesh>& pointValues() const
        {
            return this->psip_;
        }
    };

    //- cellPoint interpolation (cellPointWeight's) at particle i's centre
    //  as located last: interpolationCellPoint::interpolate's sum, in its
    //  order
    template<class Type>
    Type interpolate(const cellPointValues<Type>& interp, std::size_t i) const
    {
        const barycentric& w = bary_[i];
        const triFace& t = tets_.tri(i);
        const GeometricField<Type, pointPatchField, pointMesh>& psip = interp.pointValues();
        return
            interp.psi()[tets_.tet(i).cell()]*w[0]
          + psip[t[0]]*w[1]
          + psip[t[1]]*w[2]
          + psip[t[2]]*w[3];
    }

    //- Distance from pt to the nearest face plane of celli (> 0 inside)
    scalar insideDistance(const point& pt, label celli) const;

    const searchStatistics& statistics() const { return stats_; }

    //- The counters, for the mapping's sample searches
    searchStatistics& counters() const { return stats_; }
    void resetStatistics() { stats_ = searchStatistics(); }
};

} // End namespace poroDem
} // End namespace Foam

#endif
