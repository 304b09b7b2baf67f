#include "solidVolumeKernel.H"

#include "volFields.H"

#include <cmath>

namespace
{
//- Wendland's C2 kernel (1 - q)^4 (1 + 4q) of q^2 (0 for q >= 1)
inline Foam::scalar wendlandC2(Foam::scalar q2)
{
    if (q2 >= 1)
    {
        return 0;
    }
    const Foam::scalar q = std::sqrt(q2);
    const Foam::scalar a = 1 - q;
    return a*a*a*a*(1 + 4*q);
}
}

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
    nBins_{1, 1, 1}
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::solidVolumeKernel::update(const scalar rMax)
{
    if (rMax == updateRMax_ && updatePoints_.size() == mesh_.nPoints() && updatePoints_ == mesh_.points())
    {
        return;
    }
    updatePoints_ = mesh_.points();
    updateRMax_ = rMax;
    for (std::vector<label>& c : candidates_) c.clear();
    std::fill(anchor_.begin(), anchor_.end(), point::uniform(GREAT));

    // H_c = support h_c, h_c = 2 R_c/sqrt(3): every point of a convex cell
    // lies within R_c < H_c of its centre, so the own cell always has a
    // positive weight (support >= 1 > sqrt(3)/2)
    const pointField& points = mesh_.points();
    const vectorField& C = mesh_.cellCentres();
    const labelListList& cellPoints = mesh_.cellPoints();
    H_.setSize(mesh_.nCells());
    scalar Hmax = particleSupport*rMax;
    forAll(C, celli)
    {
        scalar R2 = 0;
        for (const label pointi : cellPoints[celli])
        {
            R2 = max(R2, magSqr(points[pointi] - C[celli]));
        }
        H_[celli] = support_*2/std::sqrt(3.0)*std::sqrt(R2);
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
    std::vector<label>& out
) const
{
    const vectorField& C = mesh_.cellCentres();
    out.clear();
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
                    if (magSqr(x - C[celli])/(H*H) < 1) out.push_back(celli);
                }
            }
        }
    }
}


void Foam::poroDem::solidVolumeKernel::weighOver
(
    const point& x,
    const scalar r,
    const label centreCell,
    const std::vector<label>& candidates
) const
{
    const vectorField& C = mesh_.cellCentres();
    const scalarField& V = mesh_.V().field();
    const scalar Hp = particleSupport*r;
    cells_.clear();
    weights_.clear();
    scalar sum = 0;
    for (const label celli : candidates)
    {
        const scalar H = max(H_[celli], Hp);
        const scalar q2 = magSqr(x - C[celli])/(H*H);
        if (q2 < 1)
        {
            const scalar w = wendlandC2(q2)*V[celli];
            cells_.push_back(celli);
            weights_.push_back(w);
            sum += w;
        }
    }

    if (!(sum > 0))
    {
        // Cannot happen for a centre inside a convex cell; keep the volume
        cells_.assign(1, centreCell);
        weights_.assign(1, 1.0);
        return;
    }
    for (scalar& w : weights_)
    {
        w /= sum;
    }
}


void Foam::poroDem::solidVolumeKernel::weigh
(
    const point& x,
    const scalar r,
    const label centreCell
) const
{
    std::vector<label> all;
    collect(x, particleSupport*r, 0, all);
    weighOver(x, r, centreCell, all);
}


void Foam::poroDem::solidVolumeKernel::sync(const std::vector<dem::ParticleId>& ids)
{
    if (order_.sync(ids))
    {
        order_.remap(candidates_, std::vector<label>());
        order_.remap(anchor_, point::uniform(GREAT));
    }
}


void Foam::poroDem::solidVolumeKernel::weighParticle
(
    const std::size_t i,
    const point& x,
    const scalar r,
    const label centreCell
)
{
    const scalar skin = skinFactor*r;
    if (magSqr(x - anchor_[i]) > skin*skin)
    {
        collect(x, particleSupport*r, skin, candidates_[i]);
        anchor_[i] = x;
    }
    weighOver(x, r, centreCell, candidates_[i]);
}


// ************************************************************************* //
