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
    for (candidateList& c : candidates_) c = candidateList();
    std::fill(anchor_.begin(), anchor_.end(), point::uniform(GREAT));

    // H_c = support h_c, h_c = 2 R_c/sqrt(3): every point of a convex cell
    // lies within R_c < H_c of its centre, so the own cell always has a
    // positive weight (support >= 1 > sqrt(3)/2)
    const pointField& points = refPoints_;
    const vectorField& C = refC_;
    const labelListList& cellPoints = mesh_.cellPoints();
    H_.setSize(mesh_.nCells());
    invH2_.setSize(mesh_.nCells());
    scalar Hmax = particleSupport*rMax;
    forAll(C, celli)
    {
        scalar R2 = 0;
        for (const label pointi : cellPoints[celli])
        {
            R2 = max(R2, magSqr(points[pointi] - C[celli]));
        }
        H_[celli] = support_*2/std::sqrt(3.0)*std::sqrt(R2);
        invH2_[celli] = 1/sqr(H_[celli]);
        Hmax = max(Hmax, H_[celli]);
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
    candidateList& out
) const
{
    const vectorField& C = refC_;
    std::vector<label>& cells = out.cells;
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

    // Their data, padded: centre 0, 1/H^2 1 (any finite q), volume 0
    const std::size_t m = cells.size();
    const std::size_t n = (m + padTo - 1)/padTo*padTo;
    out.padded = n;
    out.data.assign(5*n, 0.0);
    double* __restrict d = out.data.data();
    std::fill(d + 3*n, d + 4*n, 1.0);
    for (std::size_t j = 0; j < m; ++j)
    {
        const label c = cells[j];
        d[j] = C[c].x();
        d[n + j] = C[c].y();
        d[2*n + j] = C[c].z();
        d[3*n + j] = invH2_[c];
        d[4*n + j] = refV_[c];
    }
}


namespace
{
// Wendland's C2 kernel psi = (1 - q)^4 (1 + 4q) (0 for q >= 1): the
// unnormalised weights psi(q) V_c of the candidates (0 beyond the support
// and for the padding), branch-free so that it vectorises (a clone per
// instruction set: no FMA in any of them, so every clone gives the same
// bits); the data contiguous and padded (n entries per block): no gathers,
// no scalar remainder. Their sum over the first m.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
double kernelWeights
(
    const double x0, const double x1, const double x2, const double invHp2,
    const double* __restrict data, const std::size_t n, const std::size_t m,
    double* __restrict w
)
{
    const double* __restrict cx = data;
    const double* __restrict cy = data + n;
    const double* __restrict cz = data + 2*n;
    const double* __restrict invH2 = data + 3*n;
    const double* __restrict V = data + 4*n;
    for (std::size_t k = 0; k < n; ++k)
    {
        const double d0 = x0 - cx[k], d1 = x1 - cy[k], d2 = x2 - cz[k];
        const double h = invH2[k] < invHp2 ? invH2[k] : invHp2;
        double q2 = (d0*d0 + d1*d1 + d2*d2)*h;
        q2 = q2 < 1 ? q2 : 1;
        const double q = std::sqrt(q2);
        const double a = 1 - q;
        w[k] = a*a*a*a*(1 + 4*q)*V[k];
    }
    // One sum in list order: the zeros of the cells beyond the support add
    // nothing exactly, so any candidate list (a restart builds its own)
    // gives the same bits
    double sum = 0;
    for (std::size_t k = 0; k < m; ++k) sum += w[k];
    return sum;
}
}


Foam::scalar Foam::poroDem::solidVolumeKernel::rawWeights
(
    const point& x,
    const scalar r,
    const candidateList& candidates
) const
{
    weights_.resize(candidates.padded);
    return kernelWeights
    (
        x.x(), x.y(), x.z(), 1/sqr(particleSupport*r),
        candidates.data.data(), candidates.padded, candidates.cells.size(),
        weights_.data()
    );
}


void Foam::poroDem::solidVolumeKernel::weighOver
(
    const point& x,
    const scalar r,
    const label centreCell,
    const candidateList& candidates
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
    cells_ = candidates.cells;
    weights_.resize(cells_.size());
    const scalar inv = 1/sum;
    for (scalar& w : weights_)
    {
        w *= inv;
    }
}


const Foam::poroDem::solidVolumeKernel::candidateList&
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
    return scanScratch_;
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
    const candidateList& all = scan(x, r, xr, rr);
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
    const candidateList& all = scan(x, r, xr, rr);
    gradientsOver(xr, rr, centreCell, all);
}


bool Foam::poroDem::solidVolumeKernel::synced(const std::vector<dem::ParticleId>& ids) const
{
    return ids == order_.ids() && candidates_.size() == ids.size();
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
    if (i < candidates_.size() && magSqr(xr - anchor_[i]) <= skin*skin)
    {
        gradientsOver(xr, rr, centreCell, candidates_[i]);
        return;
    }
    collect(xr, particleSupport*rr, 0, scanScratch_);
    gradientsOver(xr, rr, centreCell, scanScratch_);
}


void Foam::poroDem::solidVolumeKernel::gradientsOver
(
    const point& xr,
    const scalar rr,
    const label centreCell,
    const candidateList& candidates
) const
{
    cells_.assign(candidates.cells.begin(), candidates.cells.end());
    const scalar invHp2 = 1/sqr(particleSupport*rr);
    const std::size_t m = cells_.size(), n = candidates.padded;
    weights_.resize(m);
    gradients_.resize(m);
    const double* __restrict cx = candidates.data.data();
    const double* __restrict cy = cx + n;
    const double* __restrict cz = cx + 2*n;
    const double* __restrict invH2 = cx + 3*n;
    const double* __restrict V = cx + 4*n;
    // psi = (1 - q)^4 (1 + 4q), dpsi/dq = -20 q (1 - q)^3 and
    // dq/dx = h d/q (q^2 = |d|^2 h): grad psi = -20 (1 - q)^3 h d, regular
    // at q = 0. A candidate beyond the support (a = 0) weighs 0 with a zero
    // gradient: it adds nothing to the sums (a kept list gives the bits of
    // a scan)
    scalar sum = 0;
    vector gradSum = Zero;
    for (std::size_t k = 0; k < m; ++k)
    {
        const vector d(xr.x() - cx[k], xr.y() - cy[k], xr.z() - cz[k]);
        const scalar h = min(invH2[k], invHp2);
        const scalar q = std::sqrt(min(magSqr(d)*h, scalar(1)));
        const scalar a = 1 - q;
        weights_[k] = a*a*a*a*(1 + 4*q)*V[k];
        gradients_[k] = (-20*a*a*a*h*V[k])*d;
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
        order_.remap(candidates_, candidateList());
        order_.remap(anchor_, point::uniform(GREAT));
    }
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
    const candidateList& candidates = keptCandidates(i, xr, rr);
    const scalar sum = rawWeights(xr, rr, candidates);
    if (!(sum > 0))
    {
        Vs[centreCell] += Vp*1.0;   // as weighOver's fallback
        return;
    }
    // Vp times the normalised weight, as weighOver and the mapping's loop
    const scalar inv = 1/sum;
    const std::vector<label>& cells = candidates.cells;
    for (std::size_t j = 0; j < cells.size(); ++j)
    {
        Vs[cells[j]] += Vp*(weights_[j]*inv);
    }
}


const Foam::poroDem::solidVolumeKernel::candidateList&
Foam::poroDem::solidVolumeKernel::keptCandidates(const std::size_t i, const point& xr, const scalar rr)
{
    // rebuilt when the ball moved more than the skin since they were made
    const scalar skin = skinFactor*rr;
    if (magSqr(xr - anchor_[i]) > skin*skin)
    {
        collect(xr, particleSupport*rr, skin, candidates_[i]);
        anchor_[i] = xr;
    }
    return candidates_[i];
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
    const candidateList& candidates = keptCandidates(i, xr, rr);
    const scalar sum = rawWeights(xr, rr, candidates);
    if (i < heldAt_.size())
    {
        heldAt_[i] = heldWeights_.size();
        heldWeights_.insert(heldWeights_.end(), weights_.begin(), weights_.begin() + candidates.cells.size());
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
    const candidateList& candidates = candidates_[i];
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
    const std::vector<label>& cells = candidates.cells;
    for (std::size_t j = 0; j < cells.size(); ++j)
    {
        Vs[cells[j]] += Vp*(w[j]*inv);
    }
}


// ************************************************************************* //
