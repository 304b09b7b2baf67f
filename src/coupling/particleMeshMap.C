#include "particleMeshMap.H"

#include "fvcGrad.H"
#include "fvcSnGrad.H"
#include "interpolationCellPoint.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>
#include <unordered_map>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::poroDem::particleMeshMap::mappingMethod>
Foam::poroDem::particleMeshMap::mappingMethodNames
({
    { mappingMethod::cellCentre, "cellCentre" },
    { mappingMethod::subParticle, "subParticle" },
    { mappingMethod::kernel, "kernel" },
});

const Foam::Enum<Foam::poroDem::particleMeshMap::forceModel>
Foam::poroDem::particleMeshMap::forceModelNames
({
    { forceModel::darcy, "darcy" },
    { forceModel::buoyancy, "buoyancy" },
    { forceModel::none, "none" },
});

const Foam::Enum<Foam::poroDem::particleMeshMap::interpolationMethod>
Foam::poroDem::particleMeshMap::interpolationMethodNames
({
    { interpolationMethod::cell, "cell" },
    { interpolationMethod::cellPoint, "cellPoint" },
    { interpolationMethod::faceGradient, "faceGradient" },
});

const Foam::Enum<Foam::poroDem::particleMeshMap::depositMethod>
Foam::poroDem::particleMeshMap::depositMethodNames
({
    { depositMethod::cell, "cell" },
    { depositMethod::cellPoint, "cellPoint" },
});


namespace
{
Foam::vector toFoam(const dem::Vec3& x)
{
    return Foam::vector(x[0], x[1], x[2]);
}

Foam::scalar sphereVolume(Foam::scalar r)
{
    return 4.0/3.0*Foam::constant::mathematical::pi*r*r*r;
}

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

// kernel: a sphere's support radius at least this times its radius, so that
// an isolated sphere in cells much smaller than it has a peak solid fraction
// <= 1: V_p psi(0)/(4 pi H^3 int_0^1 psi q^2 dq) = 14 r^3/H^3 = 1 at
// H = 14^(1/3) r = 2.41 r
const Foam::scalar kernelParticleSupport = std::cbrt(14.0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::poroDem::particleMeshMap::checkCoeffs
(
    const dictionary& coeffs,
    const wordList& valid
) const
{
    for (const word& key : coeffs.toc())
    {
        if (!valid.found(key))
        {
            FatalIOErrorInFunction(coeffs)
                << "Unknown entry '" << key << "' in " << coeffs.name()
                << "; valid entries: " << valid << exit(FatalIOError);
        }
    }
}


void Foam::poroDem::particleMeshMap::makeSamples
(
    const label nShells,
    const label nPerShell
)
{
    // Equal-volume shells [a, b] of the unit ball, each represented by its
    // volume-weighted mean radius, times nPerShell directions: a Fibonacci
    // spiral of nPerShell/2 points and their antipodes (first moment exactly
    // zero), rotated differently in each shell so that the projections on
    // any face normal are spread out (a face crossing moves few samples at
    // a time). Every sample carries the same weight 1/N.
    const scalar golden = constant::mathematical::pi*(3.0 - std::sqrt(5.0));
    const label nHalf = nPerShell/2;

    vector axis(0.3, 0.5, 0.81);
    axis /= mag(axis);

    unitSamples_.setSize(nShells*nPerShell);
    sampleRadius_ = 0;
    label s = 0;
    for (label k = 0; k < nShells; ++k)
    {
        const scalar a = std::cbrt(scalar(k)/nShells);
        const scalar b = std::cbrt(scalar(k + 1)/nShells);
        const scalar rk = 0.75*(pow4(b) - pow4(a))/(pow3(b) - pow3(a));
        sampleRadius_ = max(sampleRadius_, rk);

        // Rodrigues rotation by angle theta about axis
        const scalar theta = 1.0 + 0.7*k;
        const scalar c = std::cos(theta), sn = std::sin(theta);

        for (label i = 0; i < nHalf; ++i)
        {
            const scalar z = 1.0 - 2.0*(i + 0.5)/nHalf;
            const scalar rho = std::sqrt(max(0.0, 1.0 - z*z));
            const scalar phi = golden*i + 0.888*k;
            const vector d(rho*std::cos(phi), rho*std::sin(phi), z);
            const vector rd =
                d*c + (axis ^ d)*sn + axis*(axis & d)*(1.0 - c);

            unitSamples_[s++] = rk*rd;
            unitSamples_[s++] = -rk*rd;
        }
    }
}


void Foam::poroDem::particleMeshMap::syncCache
(
    const dem::Particles& particles
) const
{
    const std::size_t n = particles.size();
    if (cacheId_.size() == n && std::equal(cacheId_.begin(), cacheId_.end(), particles.id.begin()))
    {
        return;
    }

    // Particles were reordered, added or removed: carry the hints over by id
    const std::size_t nS = unitSamples_.size();
    std::unordered_map<dem::ParticleId, std::size_t> oldIndex;
    oldIndex.reserve(cacheId_.size());
    for (std::size_t j = 0; j < cacheId_.size(); ++j)
    {
        oldIndex[cacheId_[j]] = j;
    }

    std::vector<label> centre(n, -1);
    const bool haveSamples =
        nS > 0 && !cacheId_.empty() && sampleCell_.size() == cacheId_.size()*nS;
    std::vector<label> samples(haveSamples ? n*nS : 0, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto it = oldIndex.find(particles.id[i]);
        if (it != oldIndex.end())
        {
            centre[i] = centreCell_[it->second];
            if (haveSamples)
            {
                std::copy_n(sampleCell_.begin() + it->second*nS, nS, samples.begin() + i*nS);
            }
        }
    }

    cacheId_ = particles.id;
    centreCell_.swap(centre);
    sampleCell_.swap(samples);
}


Foam::label Foam::poroDem::particleMeshMap::walk
(
    const point& pt,
    label celli
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const cellList& cells = mesh_.cells();
    const label nInternal = mesh_.nInternalFaces();

    for (label step = 0; step <= maxWalkSteps_; ++step)
    {
        // The face plane pt is furthest beyond (outward normal distance)
        scalar worst = 0;
        label worstFace = -1;
        for (const label facei : cells[celli])
        {
            scalar s = (pt - Cf[facei]) & Sf[facei];
            if (own[facei] != celli)
            {
                s = -s;
            }
            if (s > 0)
            {
                s /= mag(Sf[facei]);
                if (s > worst)
                {
                    worst = s;
                    worstFace = facei;
                }
            }
        }

        if (worstFace < 0)
        {
            return celli;
        }
        if (worstFace >= nInternal)
        {
            return -1;
        }
        celli = (own[worstFace] == celli) ? nei[worstFace] : own[worstFace];
        ++stats_.walkSteps;
    }

    return -2;
}


Foam::label Foam::poroDem::particleMeshMap::globalFind(const point& pt) const
{
    if (!treeChecked_)
    {
        // Once per public call: rebuild the octree if the mesh has moved
        const pointField& points = mesh_.points();
        if (!search_.valid() || treePoints_.size() != points.size() || treePoints_ != points)
        {
            search_.reset(new meshSearch(mesh_, polyMesh::CELL_TETS));
            treePoints_ = points;
        }
        treeChecked_ = true;
    }
    ++stats_.globalSearches;
    return search_->findCell(pt, -1, true);
}


Foam::label Foam::poroDem::particleMeshMap::locateCentre
(
    const dem::Particles& particles,
    const std::size_t i
) const
{
    const point pt = toFoam(particles.x[i]);
    label seed = centreCell_[i];
    if (seed < 0 || seed >= mesh_.nCells())
    {
        seed = (lastCell_ >= 0 && lastCell_ < mesh_.nCells()) ? lastCell_ : 0;
    }

    label celli = walk(pt, seed);
    if (celli < 0)
    {
        celli = globalFind(pt);
    }
    if (celli < 0)
    {
        FatalErrorInFunction
            << "Particle id " << particles.id[i] << " at " << pt
            << " (radius " << particles.radius[i] << ") is outside the mesh"
            << " (bounds " << mesh_.bounds() << ")" << exit(FatalError);
    }

    ++stats_.centres;
    centreCell_[i] = celli;
    lastCell_ = celli;
    return celli;
}


Foam::scalar Foam::poroDem::particleMeshMap::insideDistance
(
    const point& pt,
    const label celli
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& own = mesh_.faceOwner();

    scalar d = GREAT;
    for (const label facei : mesh_.cells()[celli])
    {
        scalar s = ((Cf[facei] - pt) & Sf[facei])/mag(Sf[facei]);
        if (own[facei] != celli)
        {
            s = -s;
        }
        d = min(d, s);
    }
    return d;
}


void Foam::poroDem::particleMeshMap::locateAllCentres
(
    const dem::Particles& particles
) const
{
    treeChecked_ = false;
    syncCache(particles);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        locateCentre(particles, i);
    }
}


void Foam::poroDem::particleMeshMap::updatePointWeights()
{
    const pointField& points = mesh_.points();
    if (pointWeights_.size() == points.size() && weightPoints_ == points)
    {
        return;
    }

    const labelListList& pointCells = mesh_.pointCells();
    const vectorField& C = mesh_.cellCentres();
    pointWeights_.setSize(points.size());
    forAll(points, pointi)
    {
        const labelList& pc = pointCells[pointi];
        scalarList& w = pointWeights_[pointi];
        w.setSize(pc.size());
        scalar sum = 0;
        forAll(pc, j)
        {
            w[j] = 1/max(mag(points[pointi] - C[pc[j]]), VSMALL);
            sum += w[j];
        }
        forAll(w, j)
        {
            w[j] /= sum;
        }
    }
    weightPoints_ = points;
}


void Foam::poroDem::particleMeshMap::depositCellPoint
(
    const point& pt,
    const label celli,
    const scalar w,
    scalarField& Vs
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const pointField& points = mesh_.points();
    const point& Cc = mesh_.cellCentres()[celli];
    const vector dx = pt - Cc;

    // The face whose pyramid (apex Cc) contains pt: the first face plane
    // the ray Cc -> pt crosses
    label exitFace = -1;
    scalar tMin = GREAT;
    for (const label facei : mesh_.cells()[celli])
    {
        vector S = Sf[facei];
        if (own[facei] != celli)
        {
            S = -S;
        }
        const scalar a = dx & S;
        if (a > 0)
        {
            const scalar t = ((Cf[facei] - Cc) & S)/a;
            if (t < tMin)
            {
                tMin = t;
                exitFace = facei;
            }
        }
    }
    if (exitFace < 0)
    {
        Vs[celli] += w;     // pt at the cell centre
        return;
    }

    // Its tetrahedron (Cc, Cf, a, b) over an edge (a, b) of the face: the
    // one with the largest smallest barycentric weight (all >= 0 inside)
    const face& f = mesh_.faces()[exitFace];
    const vector e0 = Cf[exitFace] - Cc;
    scalar best = -GREAT;
    label bestA = -1, bestB = -1;
    scalar lambda[4] = {1, 0, 0, 0};   // Cc, Cf, a, b
    forAll(f, k)
    {
        const label pa = f[k], pb = f.nextLabel(k);
        const vector e1 = points[pa] - Cc;
        const vector e2 = points[pb] - Cc;
        const scalar det = e0 & (e1 ^ e2);
        if (mag(det) < VSMALL)
        {
            continue;
        }
        const scalar l1 = (dx & (e1 ^ e2))/det;
        const scalar l2 = (e0 & (dx ^ e2))/det;
        const scalar l3 = (e0 & (e1 ^ dx))/det;
        const scalar l0 = 1 - l1 - l2 - l3;
        const scalar m = min(min(l0, l1), min(l2, l3));
        if (m > best)
        {
            best = m;
            bestA = pa;
            bestB = pb;
            lambda[0] = l0; lambda[1] = l1; lambda[2] = l2; lambda[3] = l3;
        }
        if (m >= 0)
        {
            break;
        }
    }
    if (bestA < 0)
    {
        Vs[celli] += w;     // degenerate face
        return;
    }

    // Outside every tet (warped faces, round-off): clamp and renormalise so
    // that the weights still sum to one
    scalar sum = 0;
    for (scalar& l : lambda)
    {
        l = max(l, 0.0);
        sum += l;
    }
    const scalar ws = w/sum;

    Vs[celli] += ws*lambda[0];
    if (exitFace < mesh_.nInternalFaces())
    {
        Vs[own[exitFace]] += 0.5*ws*lambda[1];
        Vs[nei[exitFace]] += 0.5*ws*lambda[1];
    }
    else
    {
        Vs[own[exitFace]] += ws*lambda[1];
    }

    const labelListList& pointCells = mesh_.pointCells();
    const label pts[2] = {bestA, bestB};
    for (int k = 0; k < 2; ++k)
    {
        const labelList& pc = pointCells[pts[k]];
        const scalarList& pw = pointWeights_[pts[k]];
        const scalar wp = ws*lambda[2 + k];
        forAll(pc, j)
        {
            Vs[pc[j]] += wp*pw[j];
        }
    }
}


void Foam::poroDem::particleMeshMap::updateKernel(const scalar rMax)
{
    // H_c = support h_c, h_c = 2 R_c/sqrt(3): every point of a convex cell
    // lies within R_c < H_c of its centre, so the own cell always has a
    // positive weight (support >= 1 > sqrt(3)/2)
    const pointField& points = mesh_.points();
    const vectorField& C = mesh_.cellCentres();
    const labelListList& cellPoints = mesh_.cellPoints();
    kernelH_.setSize(mesh_.nCells());
    scalar Hmax = kernelParticleSupport*rMax;
    forAll(C, celli)
    {
        scalar R2 = 0;
        for (const label pointi : cellPoints[celli])
        {
            R2 = max(R2, magSqr(points[pointi] - C[celli]));
        }
        kernelH_[celli] = kernelSupport_*2/std::sqrt(3.0)*std::sqrt(R2);
        Hmax = max(Hmax, kernelH_[celli]);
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


void Foam::poroDem::particleMeshMap::kernelWeights
(
    const point& x,
    const scalar r,
    const label centreCell
) const
{
    const vectorField& C = mesh_.cellCentres();
    const scalarField& V = mesh_.V().field();
    const scalar Hp = kernelParticleSupport*r;
    kernelCells_.clear();
    kernelWeights_.clear();

    label k[3];
    for (direction d = 0; d < 3; ++d)
    {
        k[d] = min(max(label((x[d] - binOrigin_[d])/binSize_), label(0)), nBins_[d] - 1);
    }
    scalar sum = 0;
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
                    const scalar H = max(kernelH_[celli], Hp);
                    const scalar q2 = magSqr(x - C[celli])/(H*H);
                    if (q2 < 1)
                    {
                        const scalar w = wendlandC2(q2)*V[celli];
                        kernelCells_.push_back(celli);
                        kernelWeights_.push_back(w);
                        sum += w;
                    }
                }
            }
        }
    }

    if (!(sum > 0))
    {
        // Cannot happen for a centre inside a convex cell; keep the volume
        kernelCells_.assign(1, centreCell);
        kernelWeights_.assign(1, 1.0);
        return;
    }
    for (scalar& w : kernelWeights_)
    {
        w /= sum;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poroDem::particleMeshMap::particleMeshMap
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    method_
    (
        mappingMethodNames.getOrDefault("mapping", dict, mappingMethod::kernel)
    ),
    force_(forceModelNames.getOrDefault("particleForce", dict, forceModel::darcy)),
    interpolation_
    (
        interpolationMethodNames.getOrDefault
        (
            "pressureInterpolation", dict, interpolationMethod::cellPoint
        )
    ),
    deposit_(depositMethod::cell),
    maxPorosity_(0.9),
    sampleRadius_(0),
    kernelSupport_(0),
    binOrigin_(Zero),
    binSize_(1),
    nBins_{1, 1, 1},
    maxWalkSteps_(max(label(100), label(4*std::cbrt(scalar(mesh.nCells()))))),
    lastCell_(-1),
    treeChecked_(false)
{
    if (method_ == mappingMethod::subParticle)
    {
        const dictionary coeffs(dict.subOrEmptyDict("subParticleCoeffs"));
        checkCoeffs(coeffs, wordList({"shells", "pointsPerShell", "deposit"}));
        deposit_ = depositMethodNames.getOrDefault("deposit", coeffs, depositMethod::cell);
        const label nShells = coeffs.getOrDefault<label>("shells", 4);
        const label nPerShell = coeffs.getOrDefault<label>("pointsPerShell", 16);
        if (nShells < 1 || nPerShell < 2 || nPerShell % 2 != 0)
        {
            FatalIOErrorInFunction(dict)
                << "subParticleCoeffs in " << dict.name() << ": shells ("
                << nShells << ") must be >= 1 and pointsPerShell ("
                << nPerShell << ") even and >= 2" << exit(FatalIOError);
        }
        makeSamples(nShells, nPerShell);
    }
    if (method_ == mappingMethod::kernel)
    {
        const dictionary coeffs(dict.subOrEmptyDict("kernelCoeffs"));
        checkCoeffs(coeffs, wordList({"support"}));
        kernelSupport_ = coeffs.getOrDefault<scalar>("support", 2);
        if (!(kernelSupport_ >= 1 && kernelSupport_ <= 100))
        {
            FatalIOErrorInFunction(dict)
                << "kernelCoeffs.support in " << dict.name() << " must lie in"
                << " [1, 100] (support radius / cell size), not "
                << kernelSupport_ << exit(FatalIOError);
        }
    }

    if (force_ == forceModel::darcy)
    {
        const dictionary coeffs(dict.subOrEmptyDict("darcyCoeffs"));
        checkCoeffs(coeffs, wordList({"maxPorosity"}));
        maxPorosity_ = coeffs.getOrDefault<scalar>("maxPorosity", 0.9);
        if (!(maxPorosity_ >= 0 && maxPorosity_ < 1))
        {
            FatalIOErrorInFunction(dict)
                << "darcyCoeffs.maxPorosity in " << dict.name()
                << " must be in [0, 1), not " << maxPorosity_
                << exit(FatalIOError);
        }
    }

    Info<< "particleMeshMap: mapping " << mappingMethodNames[method_];
    if (method_ == mappingMethod::subParticle)
    {
        Info<< " (" << unitSamples_.size() << " samples per particle, deposit "
            << depositMethodNames[deposit_] << ")";
    }
    if (method_ == mappingMethod::kernel)
    {
        Info<< " (Wendland C2, support " << kernelSupport_ << " cell sizes)";
    }
    Info<< ", particleForce " << forceModelNames[force_];
    if (force_ == forceModel::darcy)
    {
        Info<< " (maxPorosity " << maxPorosity_ << ")";
    }
    Info<< ", pressureInterpolation "
        << interpolationMethodNames[interpolation_] << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::particleMeshMap::solidVolume
(
    const dem::Particles& particles,
    scalarField& Vs
)
{
    solidVolume(particles, Vs, nullptr);
}


void Foam::poroDem::particleMeshMap::solidVolume
(
    const dem::Particles& particles,
    scalarField& Vs,
    const std::vector<char>* include
)
{
    if (include && include->size() != particles.size())
    {
        FatalErrorInFunction
            << "include sized " << include->size() << " for " << particles.size() << " particles"
            << abort(FatalError);
    }
    Vs.setSize(mesh_.nCells());
    Vs = 0;

    treeChecked_ = false;
    syncCache(particles);

    const label nS = unitSamples_.size();
    if (method_ == mappingMethod::subParticle && sampleCell_.size() != particles.size()*nS)
    {
        sampleCell_.assign(particles.size()*nS, -1);
    }
    if (method_ == mappingMethod::kernel)
    {
        scalar rMax = 0;
        for (const double r : particles.radius)
        {
            rMax = max(rMax, r);
        }
        updateKernel(rMax);
    }

    const bool smooth =
        method_ == mappingMethod::subParticle && deposit_ == depositMethod::cellPoint;
    if (smooth)
    {
        updatePointWeights();
    }

    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (include && !(*include)[i]) continue;
        const point centre = toFoam(particles.x[i]);
        const label celli = locateCentre(particles, i);
        const scalar r = particles.radius[i];
        const scalar Vp = sphereVolume(r);

        if (method_ == mappingMethod::cellCentre)
        {
            Vs[celli] += Vp;
            continue;
        }
        if (method_ == mappingMethod::kernel)
        {
            kernelWeights(centre, r, celli);
            for (std::size_t j = 0; j < kernelCells_.size(); ++j)
            {
                Vs[kernelCells_[j]] += Vp*kernelWeights_[j];
            }
            continue;
        }

        label* cache = sampleCell_.data() + i*nS;

        // All samples inside the centre's cell: one addition, same result
        if (!smooth && insideDistance(centre, celli) > sampleRadius_*r)
        {
            Vs[celli] += Vp;
            std::fill(cache, cache + nS, celli);
            ++stats_.wholeInCell;
            continue;
        }

        const scalar w = Vp/nS;
        for (label s = 0; s < nS; ++s)
        {
            const point pt = centre + r*unitSamples_[s];
            const label seed = (cache[s] >= 0 && cache[s] < mesh_.nCells()) ? cache[s] : celli;

            label cs = walk(pt, seed);
            if (cs == -1 && seed != celli)
            {
                cs = walk(pt, celli);   // non-convex mesh: retry from the centre
            }
            if (cs == -2)
            {
                cs = globalFind(pt);
            }
            if (cs < 0)
            {
                // Outside the mesh (sphere touching a wall): keep the volume
                // in the centre's cell
                cache[s] = celli;
                Vs[celli] += w;
                ++stats_.outsideSamples;
                continue;
            }
            cache[s] = cs;
            if (smooth)
            {
                depositCellPoint(pt, cs, w, Vs);
            }
            else
            {
                Vs[cs] += w;
            }
        }
        stats_.samples += nS;
    }
}


void Foam::poroDem::particleMeshMap::particlePressure
(
    const volScalarField& p,
    const dem::Particles& particles,
    std::vector<double>& pp
) const
{
    locateAllCentres(particles);
    pp.resize(particles.size());

    if (interpolation_ == interpolationMethod::cell)
    {
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            pp[i] = p[centreCell_[i]];
        }
        return;
    }

    const interpolationCellPoint<scalar> interp(p);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        pp[i] = interp.interpolate(toFoam(particles.x[i]), centreCell_[i]);
    }
}


void Foam::poroDem::particleMeshMap::fluidForces
(
    const volScalarField& p,
    const volScalarField& porosity,
    const dem::Particles& particles,
    std::vector<dem::Vec3>& F
) const
{
    F.assign(particles.size(), dem::Vec3::Zero());
    if (force_ == forceModel::none || particles.empty())
    {
        return;
    }

    locateAllCentres(particles);

    const tmp<volVectorField> tgradP(fvc::grad(p));
    const volVectorField& gradP = tgradP();
    autoPtr<interpolationCellPoint<vector>> interp;
    tmp<surfaceScalarField> tsn;
    if (interpolation_ == interpolationMethod::cellPoint)
    {
        interp.reset(new interpolationCellPoint<vector>(gradP));
    }
    else if (interpolation_ == interpolationMethod::faceGradient)
    {
        tsn = fvc::snGrad(p);
    }

    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const label celli = centreCell_[i];
        const vector g =
            tsn.valid() ? faceGradient(tsn(), toFoam(particles.x[i]), celli)
          : interp.valid() ? interp->interpolate(toFoam(particles.x[i]), celli)
          : gradP[celli];

        scalar factor = 1;
        if (force_ == forceModel::darcy)
        {
            // 1/(1-n) with n clamped to [0, maxPorosity]: never singular
            const scalar n = min(max(porosity[celli], 0.0), maxPorosity_);
            factor = 1/(1 - n);
        }

        const vector f = -sphereVolume(particles.radius[i])*factor*g;
        F[i] = dem::Vec3(f.x(), f.y(), f.z());
    }
}


Foam::vector Foam::poroDem::particleMeshMap::faceGradient
(
    const surfaceScalarField& sn,
    const point& x,
    const label celli
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    // Distances below this fraction of the cell size count as on the face
    const scalar tiny = 1e-6*Foam::cbrt(mesh_.V()[celli]);

    symmTensor T(Zero);
    vector v(Zero);
    for (const label facei : mesh_.cells()[celli])
    {
        scalar g;
        if (facei < mesh_.nInternalFaces())
        {
            g = sn[facei];
        }
        else
        {
            const label patchi = patches.whichPatch(facei);
            const fvsPatchScalarField& snp = sn.boundaryField()[patchi];
            if (snp.empty()) continue;      // empty patches (2D)
            g = snp[facei - patches[patchi].start()];
        }
        const scalar magS = mag(Sf[facei]);
        const scalar w = 1/max(mag((x - Cf[facei]) & Sf[facei])/magS, tiny);
        T += (w/magS)*sqr(Sf[facei]);
        v += w*Sf[facei]*g;
    }
    return inv(T) & v;
}


void Foam::poroDem::particleMeshMap::addParticleForces
(
    const volScalarField& p,
    const volScalarField& porosity,
    dem::Particles& particles
) const
{
    std::vector<dem::Vec3> F;
    fluidForces(p, porosity, particles, F);
    for (std::size_t i = 0; i < F.size(); ++i)
    {
        particles.force[i] += F[i];
    }
}


Foam::vector Foam::poroDem::particleMeshMap::patchForce
(
    const volScalarField& p,
    const label patchi
)
{
    const fvMesh& mesh = p.mesh();
    if (patchi < 0 || patchi >= mesh.boundary().size())
    {
        FatalErrorInFunction
            << "No patch " << patchi << " in the mesh of " << p.name()
            << " (" << mesh.boundary().size() << " patches)" << exit(FatalError);
    }
    return gSum(p.boundaryField()[patchi]*mesh.Sf().boundaryField()[patchi]);
}


// ************************************************************************* //
