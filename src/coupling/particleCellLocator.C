#include "particleCellLocator.H"
#include "demVectors.H"
#include "meshPointsEvent.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::poroDem::particleCellLocator::particleCellLocator(const fvMesh& mesh)
:
    mesh_(mesh),
    maxWalkSteps_(max(label(100), label(4*std::cbrt(scalar(mesh.nCells()))))),
    centreCell_(-1),
    centreAt_(dem::Vec3::Constant(std::numeric_limits<double>::quiet_NaN())),
    tets_(mesh),
    bary_(barycentric(1, 0, 0, 0)),
    lastCell_(-1),
    treeChecked_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::poroDem::particleCellLocator::beginSearch() const
{
    treeChecked_ = false;
    const label event = meshPointsEvent(mesh_);
    if (event >= 0 && event == centrePointsEvent_) return;
    const pointField& points = mesh_.points();
    if (centrePoints_.size() != points.size() || centrePoints_ != points)
    {
        centreAt_.reset();
        tets_.reset();
        centrePoints_ = points;
        if (partOfMesh_) partBounds_ = boundBox(points, false);
    }
    centrePointsEvent_ = event;
}


Foam::label Foam::poroDem::particleCellLocator::walk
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


Foam::label Foam::poroDem::particleCellLocator::globalFind(const point& pt) const
{
    if (!treeChecked_)
    {
        // Once per public call: rebuild the octree if the mesh has moved
        const label event = meshPointsEvent(mesh_);
        const pointField& points = mesh_.points();
        if
        (
            !search_.valid()
         || ((event < 0 || event != treePointsEvent_)
          && (treePoints_.size() != points.size() || treePoints_ != points))
        )
        {
            search_.reset(new meshSearch(mesh_, polyMesh::CELL_TETS));
            treePoints_ = points;
        }
        treePointsEvent_ = event;
        treeChecked_ = true;
    }
    ++stats_.globalSearches;
    return search_->findCell(pt, -1, true);
}


Foam::label Foam::poroDem::particleCellLocator::locateCentre
(
    const dem::Particles& particles,
    const std::size_t i
) const
{
    const point pt = demIO::toVector(particles.x[i]);
    label seed = centreCell_[i];
    if (seed >= 0 && seed < mesh_.nCells() && centreAt_[i] == particles.x[i])
    {
        ++stats_.centres;
        lastCell_ = seed;
        return seed;
    }
    barycentric w;
    if (tets_.holds(i, pt, w))
    {
        const label celli = tets_.tet(i).cell();
        ++stats_.centres;
        centreCell_[i] = celli;
        centreAt_[i] = particles.x[i];
        bary_[i] = w;
        lastCell_ = celli;
        return celli;
    }
    if (partOfMesh_)
    {
        // Outside this part's box (most of the halo): not here
        const scalar tol = 1e-9*mag(partBounds_.span());
        if (!partBounds_.contains(pt) && magSqr(pt - partBounds_.nearest(pt)) > tol*tol)
        {
            centreCell_[i] = -1;
            return -1;
        }
    }
    if (seed < 0 || seed >= mesh_.nCells())
    {
        seed = (lastCell_ >= 0 && lastCell_ < mesh_.nCells()) ? lastCell_ : 0;
    }

    label celli = walk(pt, seed);
    if (celli < 0)
    {
        celli = globalFind(pt);
    }
    if (celli < 0 && partOfMesh_)
    {
        centreCell_[i] = -1;
        return -1;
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
    centreAt_[i] = particles.x[i];
    tets_.locate(i, pt, celli, w);
    bary_[i] = w;
    lastCell_ = celli;
    return celli;
}


void Foam::poroDem::particleCellLocator::locateAllCentres
(
    const dem::Particles& particles
) const
{
    beginSearch();
    sync(particles);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        locateCentre(particles, i);
    }
}


Foam::scalar Foam::poroDem::particleCellLocator::insideDistance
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


// ************************************************************************* //
