#include "solidVolumeMap.H"
#include "demVectors.H"

#include "mathematicalConstants.H"

#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::poroDem::solidVolumeMap::makeSamples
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


void Foam::poroDem::solidVolumeMap::updatePointWeights()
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


void Foam::poroDem::solidVolumeMap::depositCellPoint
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poroDem::solidVolumeMap::solidVolumeMap
(
    const fvMesh& mesh,
    const particleCellLocator& locator,
    const settings& s
)
:
    mesh_(mesh),
    locator_(locator),
    method_(s.method),
    deposit_(s.deposit),
    sampleRadius_(0),
    kernel_(mesh, s.kernelSupport),
    sampleCell_(-1)
{
    if (method_ == mappingMethod::subParticle)
    {
        makeSamples(s.shells, s.pointsPerShell);
        sampleCell_.setWidth(unitSamples_.size());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::solidVolumeMap::solidVolume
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

    locator_.beginSearch();
    locator_.sync(particles);

    const label nS = unitSamples_.size();
    if (method_ == mappingMethod::subParticle)
    {
        sampleCell_.sync(particles.id);
    }
    if (method_ == mappingMethod::kernel)
    {
        scalar rMax = 0;
        for (const double r : particles.radius)
        {
            rMax = max(rMax, r);
        }
        // (parallel: the bins of every rank for the same balls)
        if (copySum_) reduce(rMax, maxOp<scalar>());
        kernel_.update(rMax);
        kernel_.sync(particles.id);
        if (copySum_)
        {
            depositAcrossRanks(particles, Vs, include);
            return;
        }
    }

    const bool smooth =
        method_ == mappingMethod::subParticle && deposit_ == depositMethod::cellPoint;
    if (smooth)
    {
        updatePointWeights();
    }

    particleCellLocator::searchStatistics& stats = locator_.counters();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (include && !(*include)[i]) continue;
        const point centre = demIO::toVector(particles.x[i]);
        const label celli = locator_.locateCentre(particles, i);
        const scalar r = particles.radius[i];
        const scalar Vp = dem::sphereVolume(r);

        if (method_ == mappingMethod::cellCentre)
        {
            Vs[celli] += Vp;
            continue;
        }
        if (method_ == mappingMethod::kernel)
        {
            kernel_.depositParticle(i, centre, r, celli, Vp, Vs);
            continue;
        }

        label* cache = sampleCell_.block(i);

        // All samples inside the centre's cell: one addition, same result
        if (!smooth && locator_.insideDistance(centre, celli) > sampleRadius_*r)
        {
            Vs[celli] += Vp;
            std::fill(cache, cache + nS, celli);
            ++stats.wholeInCell;
            continue;
        }

        const scalar w = Vp/nS;
        for (label s = 0; s < nS; ++s)
        {
            const point pt = centre + r*unitSamples_[s];
            const label seed = (cache[s] >= 0 && cache[s] < mesh_.nCells()) ? cache[s] : celli;

            label cs = locator_.walk(pt, seed);
            if (cs == -1 && seed != celli)
            {
                cs = locator_.walk(pt, celli);   // non-convex mesh: retry from the centre
            }
            if (cs == -2)
            {
                cs = locator_.globalFind(pt);
            }
            if (cs < 0)
            {
                // Outside the mesh (sphere touching a wall): keep the volume
                // in the centre's cell
                cache[s] = celli;
                Vs[celli] += w;
                ++stats.outsideSamples;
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
        stats.samples += nS;
    }
}


void Foam::poroDem::solidVolumeMap::depositAcrossRanks
(
    const dem::Particles& particles,
    scalarField& Vs,
    const std::vector<char>* include
)
{
    // The sum of each ball's weights over this rank's cells, summed over
    // the ranks, then the deposit into this rank's cells: the serial
    // weights but for the order of the sum
    const std::size_t n = particles.size();
    std::vector<double> sum(n, 0.0);
    std::vector<label> centre(n, -1);
    kernel_.holdWeights(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (include && !(*include)[i]) continue;
        centre[i] = locator_.locateCentre(particles, i);
        sum[i] = kernel_.rawSum(i, demIO::toVector(particles.x[i]), particles.radius[i]);
    }
    copySum_(sum);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (include && !(*include)[i]) continue;
        const scalar r = particles.radius[i];
        kernel_.depositWithSum(i, demIO::toVector(particles.x[i]), r, centre[i], dem::sphereVolume(r), sum[i], Vs);
    }
}


// ************************************************************************* //
