/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::particleMeshMap

Description
    Particle <-> mesh coupling of couplingModel meshDarcy (doc/meshDarcy.md,
    section "Particle-mesh coupling"):

    - particles -> mesh: the solid volume of the spheres in each cell, with
      a run-time selectable method (`mapping`):
        cellCentre   each sphere's whole volume goes to the cell containing
                     its centre (jumps by V_p when a centre crosses a face);
        subParticle  (default) each sphere is represented by a fixed set of
                     sample points with equal weights V_p/N (N = shells x
                     pointsPerShell); each weight goes to the cell containing
                     its sample point (`deposit cell`, default: a cell's
                     solid volume jumps by V_p/N when a sample crosses a
                     face), or is shared out continuously (`deposit
                     cellPoint`: the transpose of cell-point interpolation,
                     below). Conservative by construction, any ratio
                     cell/particle.
        kernel       each sphere's volume is spread over the cells whose
                     centre lies within their support H_c of the sphere's
                     centre, with weights psi(|x_c - x_p|/H_c) V_c normalised
                     to sum 1 (exactly conservative). psi is Wendland's C2
                     kernel (1 - q)^4 (1 + 4q): weights enter and leave at
                     zero with two vanishing derivatives, so every cell's Vs
                     is a C2 function of the particle positions (and of the
                     mesh points). H_c = max(support h_c, 2.41 r_p), h_c =
                     2 R_c/sqrt(3) (R_c: largest centre-to-point distance of
                     the cell; h_c = edge for a cube); support >= 1 puts the
                     own cell's centre always inside, 2.41 r_p keeps an
                     isolated sphere's peak solid fraction <= 1 in cells much
                     smaller than it. Cells are found on a bin grid of
                     cell centres (bins of the largest H). Use it with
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
      normalised over the mesh's cells, so no volume is ever lost; a centre
      outside the mesh is a FatalError naming the particle.

    - mesh -> particles: p at the centres, and the fluid force
        darcy     F = -V_p grad(p)/(1 - n)  (default; buoyancy + drag: the
                  total force of the water on the solid in the Darcy regime)
        buoyancy  F = -V_p grad(p)
        none      no force
      grad(p) = fvc::grad(p) (system/fvSchemes `grad(p)`), p and grad(p)
      taken at the centre by `pressureInterpolation cellPoint` (default,
      continuous across faces) or `cell` (the value of the centre's cell);
      or `faceGradient`: grad(p) from the compact face-normal gradients
      snGrad(p) of the centre's cell, weighted by 1/(distance to each face's
      plane) (linear between opposite faces of a hex, the face's own
      snGrad on the face), so that the force sees the odd-even pressure
      mode that fvc::grad misses and matches the Darcy fluxes (p itself
      is then interpolated cellPoint).
      n is the porosity of the centre's cell, clamped to
      [0, darcyCoeffs.maxPorosity] (default 0.9, i.e. at most 10 V_p |grad p|)
      so that a nearly empty cell cannot make 1/(1-n) blow up.

    - mesh -> walls: patchForce = sum_f p_f Sf over a patch.

    Cell location is incremental: the cell of every centre and every sample
    is remembered (keyed by particle id, so reordering is harmless) and the
    next search walks from it across faces (face-plane test); the octree of
    meshSearch (CELL_TETS) is only the fallback for new particles or failed
    walks, and is rebuilt when the mesh points have moved. A sphere whose
    sample radius lies inside its centre cell's face planes is mapped in
    one go (no sample searches). Serial only.

    meshDarcyCoeffs entries read here (all optional):
    \verbatim
    mapping                 kernel;         // cellCentre | subParticle | kernel (default)
    subParticleCoeffs       { shells 4; pointsPerShell 16; deposit cell; }
    kernelCoeffs            { support 2; }  // H_c / h_c, >= 1
    particleForce           darcy;          // darcy | buoyancy | none
    darcyCoeffs             { maxPorosity 0.9; }
    pressureInterpolation   cellPoint;      // cellPoint | cell | faceGradient
    \endverbatim

SourceFiles
    particleMeshMap.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_particleMeshMap_H
#define poroDem_particleMeshMap_H

#include "fvMesh.H"
#include "volFields.H"
#include "Enum.H"
#include "autoPtr.H"
#include "meshSearch.H"

#include "dem/Particles.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class particleMeshMap
{
public:

    enum class mappingMethod { cellCentre, subParticle, kernel };
    enum class forceModel { darcy, buoyancy, none };
    enum class interpolationMethod { cell, cellPoint, faceGradient };
    enum class depositMethod { cell, cellPoint };

    static const Enum<mappingMethod> mappingMethodNames;
    static const Enum<forceModel> forceModelNames;
    static const Enum<interpolationMethod> interpolationMethodNames;
    static const Enum<depositMethod> depositMethodNames;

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
    mappingMethod method_;
    forceModel force_;
    interpolationMethod interpolation_;
    depositMethod deposit_;
    scalar maxPorosity_;

    //- grad(p) at x in cell celli from the face-normal gradients sn
    //  (faceGradient): (sum w S S/|S|)^-1 sum w S sn, w = 1/distance to the
    //  face plane; exact for a uniform gradient
    vector faceGradient
    (
        const surfaceScalarField& sn,
        const point& x,
        const label celli
    ) const;

    //- Sample offsets of the unit sphere (subParticle), and their max radius
    List<vector> unitSamples_;
    scalar sampleRadius_;

    //- kernel: support factor, support radius H_c of each cell [m] and the
    //  bin grid of the cell centres (rebuilt by every solidVolume call)
    scalar kernelSupport_;
    scalarField kernelH_;
    point binOrigin_;
    scalar binSize_;
    label nBins_[3];
    labelList binStart_;
    labelList binCells_;
    mutable std::vector<label> kernelCells_;
    mutable std::vector<scalar> kernelWeights_;

    //- Walks longer than this fall back to the octree
    label maxWalkSteps_;

    // Location caches (hints only: every use is re-verified)
    mutable std::vector<dem::ParticleId> cacheId_;
    mutable std::vector<label> centreCell_;
    mutable std::vector<label> sampleCell_;   // nParticles x nSamples
    mutable label lastCell_;

    // deposit cellPoint: inverse-distance weights of the cells around each
    // point (mesh_.pointCells() order), for the points in weightPoints_
    scalarListList pointWeights_;
    pointField weightPoints_;

    // Octree fallback, rebuilt when the points differ from treePoints_
    mutable autoPtr<meshSearch> search_;
    mutable pointField treePoints_;
    mutable bool treeChecked_;

    mutable searchStatistics stats_;


    // Private Member Functions

        //- Build the sample set (equal-volume shells x antipodal directions)
        void makeSamples(label nShells, label nPerShell);

        //- Bring the caches in line with the particles' ids (reordering,
        //  added or removed particles)
        void syncCache(const dem::Particles& particles) const;

        //- Walk from seed to the cell whose face planes contain pt.
        //  -1: left the mesh through a boundary face, -2: did not converge
        label walk(const point& pt, label seed) const;

        //- Octree search (CELL_TETS); -1 if outside the mesh
        label globalFind(const point& pt) const;

        //- Cell of particle i's centre (cache -> walk -> octree); FatalError
        //  naming the particle when it is outside the mesh
        label locateCentre(const dem::Particles& particles, std::size_t i) const;

        //- Distance from pt to the nearest face plane of celli (> 0 inside)
        scalar insideDistance(const point& pt, label celli) const;

        //- Particle i's centre cells located for all particles (mutable cache)
        void locateAllCentres(const dem::Particles& particles) const;

        //- deposit cellPoint: recompute pointWeights_ if the points moved
        void updatePointWeights();

        //- deposit cellPoint: share w among the cells around pt (in celli)
        void depositCellPoint(const point& pt, label celli, scalar w, scalarField& Vs) const;

        //- kernel: H_c of every cell and the bin grid for spheres up to rMax
        void updateKernel(scalar rMax);

        //- kernel: the cells within reach of a sphere (centre x, radius r)
        //  and their normalised weights in kernelCells_/kernelWeights_
        void kernelWeights(const point& x, scalar r, label centreCell) const;

        void checkCoeffs(const dictionary& coeffs, const wordList& valid) const;

public:

    //- dict = meshDarcyCoeffs of constant/couplingProperties
    particleMeshMap(const fvMesh& mesh, const dictionary& dict);

    //- No copy
    particleMeshMap(const particleMeshMap&) = delete;
    void operator=(const particleMeshMap&) = delete;


    // Access

        mappingMethod method() const { return method_; }
        forceModel particleForce() const { return force_; }
        interpolationMethod pressureInterpolation() const { return interpolation_; }
        depositMethod deposit() const { return deposit_; }
        scalar kernelSupport() const { return kernelSupport_; }

        //- kernel: support radius H_c of each cell at the last solidVolume
        const scalarField& kernelSupportRadius() const { return kernelH_; }
        scalar maxPorosity() const { return maxPorosity_; }

        //- Sample offsets for a unit radius (empty for cellCentre)
        const List<vector>& unitSamples() const { return unitSamples_; }

        const searchStatistics& statistics() const { return stats_; }
        void resetStatistics() { stats_ = searchStatistics(); }


    // Particles -> mesh

        //- Solid volume of the particles in each cell [m3] (Vs resized to
        //  nCells); sum = total particle volume to round-off. Call after any
        //  mesh motion.
        void solidVolume(const dem::Particles& particles, scalarField& Vs);

        //- The same for the particles with include[i] != 0 only (one entry
        //  per particle): meshDarcy's rattlers
        void solidVolume
        (
            const dem::Particles& particles,
            scalarField& Vs,
            const std::vector<char>* include
        );


    // Mesh -> particles and walls

        //- Pressure at each particle centre
        void particlePressure
        (
            const volScalarField& p,
            const dem::Particles& particles,
            std::vector<double>& pp
        ) const;

        //- Fluid force on each particle (particleForce model), not added
        void fluidForces
        (
            const volScalarField& p,
            const volScalarField& porosity,
            const dem::Particles& particles,
            std::vector<dem::Vec3>& F
        ) const;

        //- fluidForces added to particles.force
        void addParticleForces
        (
            const volScalarField& p,
            const volScalarField& porosity,
            dem::Particles& particles
        ) const;

        //- Pressure force of the fluid on the wall behind patch patchi:
        //  sum over its faces p_f Sf (Sf out of the fluid, into the wall)
        static vector patchForce(const volScalarField& p, label patchi);
};

} // End namespace poroDem
} // End namespace Foam

#endif
