/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::solidVolumeMap

Description
    Particles -> mesh part of particleMeshMap: the solid volume of the
    spheres in each cell, by one of three methods (`mapping`):

        cellCentre   each sphere's whole volume goes to the cell containing
                     its centre (jumps by V_p when a centre crosses a face);
        subParticle  each sphere is represented by a fixed set of sample
                     points with equal weights V_p/N (N = shells x
                     pointsPerShell); each weight goes to the cell containing
                     its sample point (`deposit cell`, default: a cell's
                     solid volume jumps by V_p/N when a sample crosses a
                     face), or is shared out continuously (`deposit
                     cellPoint`: the transpose of cell-point interpolation,
                     below). Conservative by construction, any ratio
                     cell/particle.
        kernel       (default) a Wendland C2 kernel over the cells around
                     the sphere's centre (solidVolumeKernel.H). Use it with
                     stiff water: no jumps, and ~0.5 us per particle.

    deposit cellPoint: the sample's cell is split into tetrahedra (cell
    centre, face centre, two points of a face edge); the barycentric
    weights of the sample in its tetrahedron go to the cell (cell centre),
    half to each cell of the face (face centre, all to the owner on a
    boundary face) and to the cells around each point (inverse-distance
    weights of the cell centres, normalised per point). The weights are
    continuous in the sample position (shared faces and edges have the
    same weights from both sides), so Vs changes continuously as spheres
    move; the cost is a kernel about one cell wide and ~5x more time.

    subParticle samples outside the mesh (a sphere touching a wall) are
    given to the cell of the sphere's centre, and kernel weights are
    normalised over the mesh's cells, so no volume is ever lost. The cell of
    every sample is remembered by particle id (dem::HeldById) and the next
    search walks from it; a sphere whose sample radius lies inside its
    centre cell's face planes is mapped in one go (no sample searches).

SourceFiles
    solidVolumeMap.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_solidVolumeMap_H
#define poroDem_solidVolumeMap_H

#include "particleCellLocator.H"
#include "solidVolumeKernel.H"

#include "dem/HeldById.hpp"

#include <functional>
#include <vector>

namespace Foam
{
namespace poroDem
{

class solidVolumeMap
{
public:

    enum class mappingMethod { cellCentre, subParticle, kernel };
    enum class depositMethod { cell, cellPoint };

    //- The settings of one mapping (read by particleMeshMap)
    struct settings
    {
        mappingMethod method = mappingMethod::kernel;
        depositMethod deposit = depositMethod::cell;   //!< subParticle
        label shells = 4;                               //!< subParticle
        label pointsPerShell = 16;                      //!< subParticle
        scalar kernelSupport = 0;                       //!< kernel
    };

private:

    const fvMesh& mesh_;
    const particleCellLocator& locator_;
    mappingMethod method_;
    depositMethod deposit_;

    //- Sample offsets of the unit sphere (subParticle), and their max radius
    List<vector> unitSamples_;
    scalar sampleRadius_;

    //- kernel
    solidVolumeKernel kernel_;

    //- Cell hints of the samples, nSamples per particle, by id
    dem::HeldById<label> sampleCell_;

    // deposit cellPoint: inverse-distance weights of the cells around each
    // point (mesh_.pointCells() order), for the points in weightPoints_
    scalarListList pointWeights_;
    pointField weightPoints_;

    //- A parallel run: per particle, the sum over every rank's copy
    //  (meshParticleView::sumOverCopies); empty in a serial run
    std::function<void(std::vector<double>&)> copySum_;

    //- The kernel deposit of a parallel run: each ball's weights
    //  normalised over the cells of all ranks
    void depositAcrossRanks
    (
        const dem::Particles& particles,
        scalarField& Vs,
        const std::vector<char>* include
    );


    // Private Member Functions

        //- Build the sample set (equal-volume shells x antipodal directions)
        void makeSamples(label nShells, label nPerShell);

        //- deposit cellPoint: recompute pointWeights_ if the points moved
        void updatePointWeights();

        //- deposit cellPoint: share w among the cells around pt (in celli)
        void depositCellPoint(const point& pt, label celli, scalar w, scalarField& Vs) const;

public:

    solidVolumeMap
    (
        const fvMesh& mesh,
        const particleCellLocator& locator,
        const settings& s
    );

    solidVolumeMap(const solidVolumeMap&) = delete;
    void operator=(const solidVolumeMap&) = delete;

    mappingMethod method() const { return method_; }
    depositMethod deposit() const { return deposit_; }
    scalar kernelSupport() const { return kernel_.support(); }

    //- The kernel (mapping kernel; its weights also interpolate, particleFluidForce)
    const solidVolumeKernel& kernel() const { return kernel_; }

    //- kernel: support radius H_c of each cell at the last solidVolume
    const scalarField& kernelSupportRadius() const { return kernel_.supportRadius(); }

    //- kernel: the positions given are a stretch of the mesh it was built
    //  on (solidVolumeKernel::setReferenceFrame)
    //- A parallel run (mapping kernel only): the sum over the ranks'
    //  copies of each particle
    void setCopySum(std::function<void(std::vector<double>&)> f) { copySum_ = std::move(f); }

    void setKernelFrame(const vector& scale, const vector& offset) { kernel_.setReferenceFrame(scale, offset); }

    //- Sample offsets for a unit radius (empty for cellCentre and kernel)
    const List<vector>& unitSamples() const { return unitSamples_; }

    //- Solid volume of the particles with include[i] != 0 (all for
    //  nullptr) in each cell [m3] (Vs resized to nCells); sum = their total
    //  volume to round-off. Call after any mesh motion.
    void solidVolume
    (
        const dem::Particles& particles,
        scalarField& Vs,
        const std::vector<char>* include
    );
};

} // End namespace poroDem
} // End namespace Foam

#endif
