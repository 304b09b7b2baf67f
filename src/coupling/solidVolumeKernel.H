/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::solidVolumeKernel

Description
    The `kernel` solid-volume mapping of particleMeshMap (the default):
    each sphere's volume is spread over the cells whose centre lies within
    their support H_c of the sphere's centre, with weights
    psi(|x_c - x_p|/H_c) V_c normalised to sum 1 (exactly conservative).
    psi is Wendland's C2 kernel (1 - q)^4 (1 + 4q): weights enter and leave
    at zero with two vanishing derivatives, so every cell's Vs is a C2
    function of the particle positions (and of the mesh points).
    H_c = max(support h_c, 2.41 r_p), h_c = 2 R_c/sqrt(3) (R_c: largest
    centre-to-point distance of the cell; h_c = edge for a cube); support
    >= 1 puts the own cell's centre always inside, 2.41 r_p keeps an
    isolated sphere's peak solid fraction <= 1 in cells much smaller than
    it. Cells are found on a bin grid of cell centres (bins of the largest
    H), rebuilt by update() (every solidVolume call, after mesh motion).

    \verbatim
    kernelCoeffs            { support 2; }  // H_c / h_c, in [1, 100]
    \endverbatim

SourceFiles
    solidVolumeKernel.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_solidVolumeKernel_H
#define poroDem_solidVolumeKernel_H

#include "fvMesh.H"

#include "dem/HeldById.hpp"

#include <cstddef>
#include <vector>

namespace Foam
{
namespace poroDem
{

class solidVolumeKernel
{
    const fvMesh& mesh_;

    //- Support factor, support radius H_c of each cell [m] and the bin grid
    //  of the cell centres
    scalar support_;
    scalarField H_;
    point binOrigin_;
    scalar binSize_;
    label nBins_[3];
    labelList binStart_;
    labelList binCells_;
    mutable std::vector<label> cells_;
    mutable std::vector<scalar> weights_;
    mutable std::vector<vector> gradients_;

    //- The mesh as it was built on (the blockMesh points in meshDarcy): the
    //  kernel lives there, so that it does not change when the mesh moves
    //  (without a frame, the mesh as it is: rebuilt when its points moved)
    vectorField refC_;
    scalarField refV_;
    pointField refPoints_;
    bool frameSet_ = false;
    //- Positions given -> that mesh: x_ref = offset + scale x (meshDarcy:
    //  the stretched mesh's frame back onto the blockMesh's), and the radius
    //  scale cbrt(s_x s_y s_z)
    vector refScale_ = vector::one;
    vector refOffset_ = Zero;
    scalar radiusScale_ = 1;
    bool refIdentity_ = true;
    //- rMax of the last update() (unchanged: no update)
    scalar updateRMax_ = -1;

    point toRef(const point& x) const
    {
        return refIdentity_ ? x : refOffset_ + point(cmptMultiply(refScale_, x));
    }

    //- The cells' data in the kernel's frame, one array per quantity:
    //  centre x, y, z, 1/H_c^2 (the weights multiply: the support of a
    //  ball, max(H_c, H_p), is min(1/H_c^2, 1/H_p^2) in these terms) and
    //  volume. The weights' loop gathers them by the candidates' indices, so
    //  a ball holds only those. One more entry, the padding's cell (index
    //  nCells: volume 0, so its weight is exactly 0)
    std::vector<double> cellX_, cellY_, cellZ_, cellInvH2_, cellV_;

    //- The lists are padded with the padding's cell to a multiple of padTo
    //  (the avx512 loop takes 16 per iteration: no scalar remainder)
    static constexpr std::size_t padTo = 16;
    static std::size_t padded(std::size_t m) { return (m + padTo - 1)/padTo*padTo; }
    //- scanScratch_'s cells padded; their count before
    std::size_t padScratch() const;

    //- A ball's candidate cells (a view into the flat list, or a scan):
    //  size cells, then the padding to `padded`
    struct candidateView
    {
        const label* cells;
        std::size_t size;
        std::size_t padded;
    };

    // Per particle (by id): the cells within its support plus a skin
    // around the position it had then (anchor_), so that a ball that moved
    // less than the skin weighs only those, in the order of the bin scan
    // (the same sums as a full scan). One flat list for all balls: ball i's
    // slot is candCells_[candStart_[i] ...], candSize_[i] cells (and their
    // padding) in candCapacity_[i]; a list that outgrows its slot moves to the end
    // (candWaste_ counts the slots left behind; sync() compacts)
    dem::IdOrder order_;
    std::vector<label> candCells_;
    std::vector<std::size_t> candStart_;
    std::vector<label> candSize_;
    std::vector<label> candCapacity_;
    std::size_t candWaste_ = 0;
    std::vector<point> anchor_;
    //- The scans of weigh and weighWithGradients, and a rebuild's list
    //  (kept to avoid reallocation)
    mutable std::vector<label> scanScratch_;

    candidateView kept(std::size_t i) const
    {
        return {candCells_.data() + candStart_[i], std::size_t(candSize_[i]), padded(candSize_[i])};
    }

    //- The flat list in the order of from (from[i]: ball i's slot before;
    //  npos: none), each slot its list's size (the waste gone)
    void compact(const std::vector<std::size_t>& from);

    //- The prologue of weigh and weighWithGradients: x and r in the
    //  kernel's frame (xr, rr) and the cells within its support, scanned
    //  into scanScratch_
    candidateView scan(const point& x, scalar r, point& xr, scalar& rr) const;
    //- The weights and gradients over a candidate list (xr, rr in the
    //  kernel's frame) into cells_, weights_, gradients_
    void gradientsOver(const point& xr, scalar rr, label centreCell, candidateView candidates) const;

    //- The cells in reach of x within H + skin, in bin-scan order (skin 0:
    //  exactly those with q < 1)
    void collect(const point& x, scalar Hp, scalar skin, std::vector<label>& out) const;
    //- Ball i's kept candidates (xr, rr in the kernel's frame), rebuilt
    //  with the skin when it moved beyond it
    candidateView keptCandidates(std::size_t i, const point& xr, scalar rr);
    //- The unnormalised weights over a candidate list into weights_;
    //  their sum
    scalar rawWeights(const point& x, scalar r, candidateView candidates) const;
    //- The weights over a candidate list
    void weighOver(const point& x, scalar r, label centreCell, candidateView candidates) const;

    //- The raw weights rawSum computed, per particle from heldAt_[i]
    //  (npos: none), for depositWithSum
    std::vector<scalar> heldWeights_;
    std::vector<std::size_t> heldAt_;

public:

    //- support = kernelCoeffs.support (checked by the caller)
    solidVolumeKernel(const fvMesh& mesh, scalar support);

    solidVolumeKernel(const solidVolumeKernel&) = delete;
    void operator=(const solidVolumeKernel&) = delete;

    //- A sphere's support radius is at least this times its radius
    //  (14^(1/3) = 2.41)
    static const scalar particleSupport;

    scalar support() const { return support_; }

    //- H_c of each cell at the last update()
    const scalarField& supportRadius() const { return H_; }

    //- H_c of every cell and the bin grid for spheres up to rMax, if rMax
    //  changed (then the particles' candidates too)
    void update(scalar rMax);

    //- The positions given are those of a mesh stretched from the one the
    //  kernel was built on: x_built = offset + scale x. The kernel's cells,
    //  supports and bins stay those of the built mesh, and a ball's weights
    //  are affine-invariant (its support an ellipsoid that follows the
    //  stretch), so that moving the mesh does not move its solid volume.
    void setReferenceFrame(const vector& scale, const vector& offset);

    //- The candidates follow the particles' ids (call before depositParticle)
    void sync(const std::vector<dem::ParticleId>& ids);

    //- Vs[c] += Vp w_c for particle i: the weights of weigh(), over its
    //  candidates (rebuilt when it moved more than skinFactor r since they
    //  were found; the same sums as over all cells), added as Vp*weight
    //  (call sync() first)
    void depositParticle
    (
        std::size_t i, const point& x, scalar r, label centreCell, scalar Vp, scalarField& Vs
    );

    //- A parallel run (the ball's cells on several ranks): the sum of
    //  particle i's unnormalised weights over this rank's cells (its
    //  candidates rebuilt as depositParticle does), the weights held for
    //  depositWithSum (not computed twice; holdWeights(n) first) ...
    void holdWeights(std::size_t nParticles);
    scalar rawSum(std::size_t i, const point& x, scalar r);

    //- ... and Vs[c] += Vp w_c with the sum over all ranks (centreCell -1:
    //  the centre is in another rank's cells)
    void depositWithSum
    (
        std::size_t i, const point& x, scalar r, label centreCell, scalar Vp, scalar sum, scalarField& Vs
    ) const;

    //- The skin of the candidates as a fraction of the ball's radius
    static const scalar skinFactor;

    //- The cells within reach of a sphere (centre x, radius r, its centre
    //  in centreCell) and their normalised weights: cells(), weights()
    void weigh(const point& x, scalar r, label centreCell) const;

    const std::vector<label>& cells() const { return cells_; }
    const std::vector<scalar>& weights() const { return weights_; }

    //- weigh() and the gradients of the normalised weights with respect to
    //  x (the position as given: through the reference frame), gradients();
    //  the kernel interpolant p(x) = sum w_c p_c then has the exact gradient
    //  sum p_c grad w_c, the adjoint of the solid-volume deposit (a force
    //  -V sum p_c grad w_c is minus the derivative of sum p_c Vs_c)
    void weighWithGradients(const point& x, scalar r, label centreCell) const;
    const std::vector<vector>& gradients() const { return gradients_; }

    //- The candidates are those of these ids (the last sync(), in this order)
    bool synced(const std::vector<dem::ParticleId>& ids) const;

    //- weighWithGradients for particle i of the last sync() (check synced()
    //  first) over the candidates its last deposit kept, while it is within
    //  their skin (a fresh scan otherwise): the same weights and gradients
    //  bit for bit (the same sums in the same order), and the candidates
    //  beyond the support listed with weight and gradient 0
    void weighWithGradients(std::size_t i, const point& x, scalar r, label centreCell) const;

    //- update() has been called (the supports and bins exist)
    bool ready() const { return updateRMax_ >= 0; }
};

} // End namespace poroDem
} // End namespace Foam

#endif
