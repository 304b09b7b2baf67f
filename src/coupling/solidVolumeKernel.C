#include "solidVolumeKernel.H"

#include "volFields.H"

#include <cmath>

// An isolated sphere in cells much smaller than it has a peak solid fraction
// <= 1: V_p psi(0)/(4 pi H^3 int_0^1 psi q^2 dq) = 14 r^3/H^3 = 1 at
// H = 14^(1/3) r = 2.41 r
const Foam::scalar Foam::poroDem::solidVolumeKernel::particleSupport = std::cbrt(14.0);

// A quarter of a radius: a ball in a 1 % shear moves ~0.2 r, so most keep
// their candidates for the whole test; the lists are ~1.3x the cells weighed
const Foam::scalar Foam::poroDem::solidVolumeKernel::skinFactor = 0.25;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poroDem::solidVolumeKernel::solidVolumeKernel
(
    const fvMesh& mesh,
    const scalar support
)
:
    mesh_(mesh),
    support_(support),
    binOrigin_(Zero),
    binSize_(1),
    nBins_{1, 1, 1},
    refC_(mesh.cellCentres()),
    refV_(mesh.V().field()),
    refPoints_(mesh.points())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::solidVolumeKernel::update(const scalar rMax)
{
    if (!frameSet_ && (refPoints_.size() != mesh_.nPoints() || refPoints_ != mesh_.points()))
    {
        // No frame: the kernel follows the mesh as it is
        refC_ = mesh_.cellCentres();
        refV_ = mesh_.V().field();
        refPoints_ = mesh_.points();
        updateRMax_ = -1;
    }
    if (rMax == updateRMax_) return;
    updateRMax_ = rMax;
    candCells_.clear();
    std::fill(candSize_.begin(), candSize_.end(), 0);
    std::fill(candCapacity_.begin(), candCapacity_.end(), 0);
    std::fill(candStart_.begin(), candStart_.end(), 0);
    candWaste_ = 0;
    std::fill(anchor_.begin(), anchor_.end(), point::uniform(GREAT));

    // H_c = support h_c, h_c = 2 R_c/sqrt(3): every point of a convex cell
    // lies within R_c < H_c of its centre, so the own cell always has a
    // positive weight (support >= 1 > sqrt(3)/2)
    const pointField& points = refPoints_;
    const vectorField& C = refC_;
    const labelListList& cellPoints = mesh_.cellPoints();
    const label nCells = C.size();
    H_.setSize(nCells);
    cellInvH2_.assign(nCells + 1, 1.0);
    scalar Hmax = particleSupport*rMax;
    forAll(C, celli)
    {
        scalar R2 = 0;
        for (const label pointi : cellPoints[celli])
        {
            R2 = max(R2, magSqr(points[pointi] - C[celli]));
        }
        H_[celli] = support_*2/std::sqrt(3.0)*std::sqrt(R2);
        cellInvH2_[celli] = 1/sqr(H_[celli]);
        Hmax = max(Hmax, H_[celli]);
    }
    // (the padding's cell: centre 0, 1/H^2 1 (any finite q), volume 0)
    cellX_.assign(nCells + 1, 0.0);
    cellY_.assign(nCells + 1, 0.0);
    cellZ_.assign(nCells + 1, 0.0);
    cellV_.assign(nCells + 1, 0.0);
    for (label c = 0; c < nCells; ++c)
    {
        cellX_[c] = C[c].x();
        cellY_[c] = C[c].y();
        cellZ_[c] = C[c].z();
        cellV_[c] = refV_[c];
    }

    // Bins of size >= the largest support: the cells within reach of a
    // point are in its bin and the 26 around it
    boundBox bb(C, false);
    binOrigin_ = bb.min();
    binSize_ = Hmax;
    label nTotal = 1;
    for (direction d = 0; d < 3; ++d)
    {
        nBins_[d] = max(label(1), label(std::ceil(bb.span()[d]/binSize_)));
        nTotal *= nBins_[d];
    }
    labelList binOf(C.size());
    binStart_.setSize(nTotal + 1);
    binStart_ = 0;
    forAll(C, celli)
    {
        label b = 0;
        for (direction d = 3; d-- > 0; )
        {
            const label k = min(max(label((C[celli][d] - binOrigin_[d])/binSize_), label(0)), nBins_[d] - 1);
            b = b*nBins_[d] + k;
        }
        binOf[celli] = b;
        ++binStart_[b + 1];
    }
    for (label b = 0; b < nTotal; ++b)
    {
        binStart_[b + 1] += binStart_[b];
    }
    binCells_.setSize(C.size());
    labelList fill(SubList<label>(binStart_, nTotal));
    forAll(C, celli)
    {
        binCells_[fill[binOf[celli]]++] = celli;
    }
}


void Foam::poroDem::solidVolumeKernel::collect
(
    const point& x,
    const scalar Hp,
    const scalar skin,
    std::vector<label>& cells
) const
{
    const vectorField& C = refC_;
    cells.clear();
    label k[3];
    for (direction d = 0; d < 3; ++d)
    {
        k[d] = min(max(label((x[d] - binOrigin_[d])/binSize_), label(0)), nBins_[d] - 1);
    }
    for (label i2 = max(k[2] - 1, label(0)); i2 <= min(k[2] + 1, nBins_[2] - 1); ++i2)
    {
        for (label i1 = max(k[1] - 1, label(0)); i1 <= min(k[1] + 1, nBins_[1] - 1); ++i1)
        {
            for (label i0 = max(k[0] - 1, label(0)); i0 <= min(k[0] + 1, nBins_[0] - 1); ++i0)
            {
                const label b = (i2*nBins_[1] + i1)*nBins_[0] + i0;
                for (label j = binStart_[b]; j < binStart_[b + 1]; ++j)
                {
                    const label celli = binCells_[j];
                    const scalar H = max(H_[celli], Hp) + skin;
                    if (magSqr(x - C[celli])/(H*H) < 1) cells.push_back(celli);
                }
            }
        }
    }
}


namespace
{
// Wendland's C2 kernel psi = (1 - q)^4 (1 + 4q) (0 for q >= 1): the
// unnormalised weights psi(q) V_c of the n candidates (0 beyond the
// support and for the padding), their cells' data gathered from the
// per-cell arrays; branch-free so that it vectorises (a clone per
// instruction set: no FMA in any of them, so every clone gives the same
// bits; n a multiple of 16: no scalar remainder). Their sum over the first m.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
double kernelWeights
(
    const double x0, const double x1, const double x2, const double invHp2,
    const Foam::label* __restrict cells, const std::size_t n, const std::size_t m,
    const double* __restrict cx, const double* __restrict cy, const double* __restrict cz,
    const double* __restrict invH2, const double* __restrict V,
    double* __restrict w
)
{
    for (std::size_t k = 0; k < n; ++k)
    {
        const Foam::label c = cells[k];
        const double d0 = x0 - cx[c], d1 = x1 - cy[c], d2 = x2 - cz[c];
        const double h = invH2[c] < invHp2 ? invH2[c] : invHp2;
        double q2 = (d0*d0 + d1*d1 + d2*d2)*h;
        q2 = q2 < 1 ? q2 : 1;
        const double q = std::sqrt(q2);
        const double a = 1 - q;
        w[k] = a*a*a*a*(1 + 4*q)*V[c];
    }
    // One sum in list order: the zeros of the cells beyond the support add
    // nothing exactly, so any candidate list (a restart builds its own)
    // gives the same bits
    double sum = 0;
    for (std::size_t k = 0; k < m; ++k) sum += w[k];
    return sum;
}

}


std::size_t Foam::poroDem::solidVolumeKernel::padScratch() const
{
    const std::size_t m = scanScratch_.size();
    scanScratch_.resize(padded(m), label(cellV_.size()) - 1);
    return m;
}


Foam::scalar Foam::poroDem::solidVolumeKernel::rawWeights
(
    const point& x,
    const scalar r,
    const candidateView candidates
) const
{
    weights_.resize(candidates.padded);
    return kernelWeights
    (
        x.x(), x.y(), x.z(), 1/sqr(particleSupport*r),
        candidates.cells, candidates.padded, candidates.size,
        cellX_.data(), cellY_.data(), cellZ_.data(), cellInvH2_.data(), cellV_.data(),
        weights_.data()
    );
}


void Foam::poroDem::solidVolumeKernel::weighOver
(
    const point& x,
    const scalar r,
    const label centreCell,
    const candidateView candidates
) const
{
    // Every candidate keeps its entry (weight 0 beyond the support: adding
    // it deposits nothing); the padding does not
    const scalar sum = rawWeights(x, r, candidates);

    if (!(sum > 0))
    {
        // Cannot happen for a centre inside a convex cell; keep the volume
        cells_.assign(1, centreCell);
        weights_.assign(1, 1.0);
        return;
    }
    cells_.assign(candidates.cells, candidates.cells + candidates.size);
    weights_.resize(cells_.size());
    const scalar inv = 1/sum;
    for (scalar& w : weights_)
    {
        w *= inv;
    }
}


Foam::poroDem::solidVolumeKernel::candidateView
Foam::poroDem::solidVolumeKernel::scan
(
    const point& x,
    const scalar r,
    point& xr,
    scalar& rr
) const
{
    xr = toRef(x);
    rr = r*radiusScale_;
    collect(xr, particleSupport*rr, 0, scanScratch_);
    const std::size_t m = padScratch();
    return {scanScratch_.data(), m, scanScratch_.size()};
}


void Foam::poroDem::solidVolumeKernel::weigh
(
    const point& x,
    const scalar r,
    const label centreCell
) const
{
    point xr;
    scalar rr;
    const candidateView all = scan(x, r, xr, rr);
    weighOver(xr, rr, centreCell, all);
}


void Foam::poroDem::solidVolumeKernel::weighWithGradients
(
    const point& x,
    const scalar r,
    const label centreCell
) const
{
    point xr;
    scalar rr;
    const candidateView all = scan(x, r, xr, rr);
    gradientsOver(xr, rr, centreCell, all);
}


bool Foam::poroDem::solidVolumeKernel::synced(const std::vector<dem::ParticleId>& ids) const
{
    return ids == order_.ids() && candSize_.size() == ids.size();
}


void Foam::poroDem::solidVolumeKernel::weighWithGradients
(
    const std::size_t i,
    const point& x,
    const scalar r,
    const label centreCell
) const
{
    // Its kept candidates while it is within their skin (as depositParticle
    // decides), a fresh scan otherwise
    const point xr = toRef(x);
    const scalar rr = r*radiusScale_;
    const scalar skin = skinFactor*rr;
    if (i < candSize_.size() && magSqr(xr - anchor_[i]) <= skin*skin)
    {
        gradientsOver(xr, rr, centreCell, kept(i));
        return;
    }
    collect(xr, particleSupport*rr, 0, scanScratch_);
    gradientsOver(xr, rr, centreCell, {scanScratch_.data(), scanScratch_.size(), scanScratch_.size()});
}


void Foam::poroDem::solidVolumeKernel::gradientsOver
(
    const point& xr,
    const scalar rr,
    const label centreCell,
    const candidateView candidates
) const
{
    cells_.assign(candidates.cells, candidates.cells + candidates.size);
    const scalar invHp2 = 1/sqr(particleSupport*rr);
    const std::size_t m = cells_.size();
    weights_.resize(m);
    gradients_.resize(m);
    const double* __restrict cx = cellX_.data();
    const double* __restrict cy = cellY_.data();
    const double* __restrict cz = cellZ_.data();
    const double* __restrict invH2 = cellInvH2_.data();
    const double* __restrict V = cellV_.data();
    // psi = (1 - q)^4 (1 + 4q), dpsi/dq = -20 q (1 - q)^3 and
    // dq/dx = h d/q (q^2 = |d|^2 h): grad psi = -20 (1 - q)^3 h d, regular
    // at q = 0. A candidate beyond the support (a = 0) weighs 0 with a zero
    // gradient: it adds nothing to the sums (a kept list gives the bits of
    // a scan)
    scalar sum = 0;
    vector gradSum = Zero;
    for (std::size_t k = 0; k < m; ++k)
    {
        const label c = cells_[k];
        const vector d(xr.x() - cx[c], xr.y() - cy[c], xr.z() - cz[c]);
        const scalar h = min(invH2[c], invHp2);
        const scalar q = std::sqrt(min(magSqr(d)*h, scalar(1)));
        const scalar a = 1 - q;
        weights_[k] = a*a*a*a*(1 + 4*q)*V[c];
        gradients_[k] = (-20*a*a*a*h*V[c])*d;
        sum += weights_[k];
        gradSum += gradients_[k];
    }
    if (!(sum > 0))
    {
        cells_.assign(1, centreCell);
        weights_.assign(1, 1.0);
        gradients_.assign(1, Zero);
        return;
    }
    // w = W/S: grad w = (grad W - w grad S)/S, then d x_ref/d x = refScale
    const scalar inv = 1/sum;
    for (std::size_t k = 0; k < m; ++k)
    {
        weights_[k] *= inv;
        gradients_[k] = cmptMultiply(refScale_, (gradients_[k] - weights_[k]*gradSum)*inv);
    }
}


void Foam::poroDem::solidVolumeKernel::setReferenceFrame(const vector& scale, const vector& offset)
{
    frameSet_ = true;
    refScale_ = scale;
    refOffset_ = offset;
    refIdentity_ = scale == vector::one && offset == vector::zero;
    radiusScale_ = std::cbrt(scale.x()*scale.y()*scale.z());
}


void Foam::poroDem::solidVolumeKernel::sync(const std::vector<dem::ParticleId>& ids)
{
    if (order_.sync(ids))
    {
        std::vector<std::size_t> from(ids.size());
        for (std::size_t i = 0; i < ids.size(); ++i) from[i] = order_.from(i);
        compact(from);
        order_.remap(anchor_, point::uniform(GREAT));
    }
    else if (candWaste_ > candCells_.size()/2)
    {
        std::vector<std::size_t> from(candSize_.size());
        for (std::size_t i = 0; i < from.size(); ++i) from[i] = i;
        compact(from);
    }
}


void Foam::poroDem::solidVolumeKernel::compact(const std::vector<std::size_t>& from)
{
    // The slots in the balls' order: the lists of balls near in memory near
    // in memory (the DEM's spatial sort), and no waste
    const std::size_t n = from.size();
    std::vector<label> cells;
    std::vector<std::size_t> start(n, 0);
    std::vector<label> size(n, 0);
    std::size_t total = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (from[i] != dem::IdOrder::none && from[i] < candSize_.size()) total += padded(candSize_[from[i]]);
    }
    cells.reserve(total);
    for (std::size_t i = 0; i < n; ++i)
    {
        start[i] = cells.size();
        const std::size_t j = from[i];
        if (j == dem::IdOrder::none || j >= candSize_.size()) continue;
        const label* c = candCells_.data() + candStart_[j];
        cells.insert(cells.end(), c, c + padded(candSize_[j]));
        size[i] = candSize_[j];
    }
    candCells_.swap(cells);
    candStart_.swap(start);
    candCapacity_.resize(n);
    for (std::size_t i = 0; i < n; ++i) candCapacity_[i] = padded(size[i]);
    candSize_.swap(size);
    candWaste_ = 0;
}


void Foam::poroDem::solidVolumeKernel::depositParticle
(
    const std::size_t i,
    const point& x,
    const scalar r,
    const label centreCell,
    const scalar Vp,
    scalarField& Vs
)
{
    const point xr = toRef(x);
    const scalar rr = r*radiusScale_;
    const candidateView candidates = keptCandidates(i, xr, rr);
    const scalar sum = rawWeights(xr, rr, candidates);
    if (!(sum > 0))
    {
        Vs[centreCell] += Vp*1.0;   // as weighOver's fallback
        return;
    }
    // Vp times the normalised weight, as weighOver and the mapping's loop
    const scalar inv = 1/sum;
    const label* cells = candidates.cells;
    for (std::size_t j = 0; j < candidates.size; ++j)
    {
        Vs[cells[j]] += Vp*(weights_[j]*inv);
    }
}


Foam::poroDem::solidVolumeKernel::candidateView
Foam::poroDem::solidVolumeKernel::keptCandidates(const std::size_t i, const point& xr, const scalar rr)
{
    // rebuilt when the ball moved more than the skin since they were made
    const scalar skin = skinFactor*rr;
    if (magSqr(xr - anchor_[i]) > skin*skin)
    {
        collect(xr, particleSupport*rr, skin, scanScratch_);
        const label m = padScratch();
        const label n = scanScratch_.size();
        if (n > candCapacity_[i])
        {
            // To the end, with room to grow (the next rebuilds stay)
            candWaste_ += candCapacity_[i];
            candStart_[i] = candCells_.size();
            candCapacity_[i] = n + padTo;
            candCells_.resize(candStart_[i] + candCapacity_[i]);
        }
        std::copy(scanScratch_.begin(), scanScratch_.end(), candCells_.begin() + candStart_[i]);
        candSize_[i] = m;
        anchor_[i] = xr;
    }
    return kept(i);
}


void Foam::poroDem::solidVolumeKernel::holdWeights(const std::size_t nParticles)
{
    heldWeights_.clear();
    heldAt_.assign(nParticles, std::size_t(-1));
}


Foam::scalar Foam::poroDem::solidVolumeKernel::rawSum
(
    const std::size_t i,
    const point& x,
    const scalar r
)
{
    const point xr = toRef(x);
    const scalar rr = r*radiusScale_;
    const candidateView candidates = keptCandidates(i, xr, rr);
    const scalar sum = rawWeights(xr, rr, candidates);
    if (i < heldAt_.size())
    {
        heldAt_[i] = heldWeights_.size();
        heldWeights_.insert(heldWeights_.end(), weights_.begin(), weights_.begin() + candidates.size);
    }
    return sum;
}


void Foam::poroDem::solidVolumeKernel::depositWithSum
(
    const std::size_t i,
    const point& x,
    const scalar r,
    const label centreCell,
    const scalar Vp,
    const scalar sum,
    scalarField& Vs
) const
{
    if (!(sum > 0))
    {
        if (centreCell >= 0) Vs[centreCell] += Vp*1.0;   // as weighOver's fallback
        return;
    }
    const candidateView candidates = kept(i);
    const scalar* w = nullptr;
    if (i < heldAt_.size() && heldAt_[i] != std::size_t(-1))
    {
        w = heldWeights_.data() + heldAt_[i];   // rawSum's, the same bits
    }
    else
    {
        rawWeights(toRef(x), r*radiusScale_, candidates);
        w = weights_.data();
    }
    const scalar inv = 1/sum;
    const label* cells = candidates.cells;
    for (std::size_t j = 0; j < candidates.size; ++j)
    {
        Vs[cells[j]] += Vp*(w[j]*inv);
    }
}


// ************************************************************************* //
