/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::meshFramePositions

Description
    While it lives, the particles' positions are those in the mesh's frame
    (meshStretch::frame(): the mesh lags the walls by at most the stretch
    tolerance), so that the particle <-> mesh map finds each ball in the
    cell it is in in the cell. The positions are swapped, not transformed
    back: the DEM's own come back bit for bit. The identity frame changes
    nothing.

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshFramePositions_H
#define poroDem_meshFramePositions_H

#include "meshStretch.H"
#include "demVectors.H"

#include "dem/Particles.hpp"

#include <utility>
#include <vector>

namespace Foam
{
namespace poroDem
{

class meshFramePositions
{
    dem::Particles& particles_;
    std::vector<dem::Vec3>& store_;
    bool swapped_ = false;

public:

    //- store: a work array of the caller's (kept between calls)
    meshFramePositions(dem::Particles& particles, const meshFrame& frame, std::vector<dem::Vec3>& store)
    :
        particles_(particles),
        store_(store)
    {
        if (frame.identity) return;
        // (the ghosts too: the arrays keep their extent, sizeWithGhosts)
        store_.resize(particles.x.size());
        for (std::size_t i = 0; i < particles.x.size(); ++i)
        {
            store_[i] = demIO::toVec3(frame.toMesh(demIO::toVector(particles.x[i])));
        }
        std::swap(particles_.x, store_);
        swapped_ = true;
    }

    ~meshFramePositions()
    {
        if (swapped_) std::swap(particles_.x, store_);
    }

    meshFramePositions(const meshFramePositions&) = delete;
    void operator=(const meshFramePositions&) = delete;
};

} // End namespace poroDem
} // End namespace Foam

#endif
