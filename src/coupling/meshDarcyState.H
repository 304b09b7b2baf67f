/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::meshDarcyState

Description
    meshDarcy's exact restart state <time>/uniform/meshDarcyState (17
    digits): times, counters, the mesh geometry, per cell the void and
    solid volume, p and epsilonDot, the held wall loads and particle forces
    and (sourceParticles skeleton) the skeleton's solid volume and rattlers.

    In parallel each rank writes and reads its own file (its cells; the
    times, geometry and wall loads are the same on every rank, the particle
    forces the whole set, gathered by the coupling), and the master also
    writes the whole mesh's state, meshDarcyStateWhole (the serial format,
    the cells in the whole mesh's order), for a run on another number of
    ranks: reconstructPar and decomposePar copy it with <t>/uniform, and
    each rank takes its cells by its cellProcAddressing (restrictTo).

    read() takes every entry as a token: numbers with std::from_chars
    (exact, as written), finite, counts as signed (no wrap-around) and no
    larger than the rest of the file can hold; a bad entry stops the run
    naming the file and the entry. checkVolumes() checks Vs and Vvoid
    against the cell volumes of the restored mesh.

SourceFiles
    meshDarcyState.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshDarcyState_H
#define poroDem_meshDarcyState_H

#include "fileName.H"
#include "scalarField.H"

#include "fluidLoads.H"

#include <string>
#include <vector>

namespace Foam
{
namespace poroDem
{

struct meshDarcyState
{
    static const char* const fileName_;    //!< "meshDarcyState"
    static const char* const wholeFileName_;    //!< "meshDarcyStateWhole"

    //- The number of ranks that wrote dir/meshDarcyState (its "ranks N"
    //  line; 1 without it); `fallback` if the file cannot be read (read()
    //  then reports it)
    static label ranksIn(const fileName& dir, label fallback);

    //- The ranks of the run that wrote it: a parallel run writes "ranks N"
    //  first and its own cells (processor<N>/<t>/uniform); read() refuses a
    //  part of another number of ranks than this run's (that run reads the
    //  whole mesh's state instead, meshDarcyCoupling::readState)
    label ranks = 1;

    scalar lastUpdate = 0;          //!< world time of the last fluid step
    label fluidSteps = 0;
    label couplingInterval = 1;
    scalar timeStep = 0;            //!< the DEM step
    scalarField geometry;           //!< meshStretch::geometry()
    scalarField wallGeometry;       //!< meshStretch::wallGeometry()
    scalarField Vvoid, Vs, p, epsilonDot;
    std::vector<fluidLoads::wallLoad> wallLoads;
    std::vector<dem::ParticleId> forceIds;
    std::vector<dem::Vec3> forces;
    bool skeleton = false;          //!< sourceParticles skeleton: the two below
    scalarField VsSkeleton;
    std::vector<dem::ParticleId> rattlers;

    //- Write to dir/name
    void write(const fileName& dir, const char* name = fileName_) const;

    //- Parallel: the whole mesh's state on the master (the per-cell fields
    //  placed by each rank's cellProcAddressing into nCells cells; the rest
    //  is the same on every rank); empty fields elsewhere. Collective.
    meshDarcyState gathered(const labelUList& addressing, label nCells) const;

    //- Keep the cells of this rank's part (addressing: its cells' indices
    //  in the whole mesh)
    void restrictTo(const labelUList& addressing);

    //- Read dir/meshDarcyState: nCells cells, a geometry of nGeometry
    //  entries (3: the cylinder's radius, bottom, top), nLoads wall loads
    //  and the skeleton's entries if skeleton is set; the restart time
    //  (lastUpdate not later) and DEM step for the range checks
    //  (name: the file in dir; anyRanks: a whole mesh's state, read by a
    //  run on any number of ranks)
    void read
    (
        const fileName& dir,
        const char* name,
        bool anyRanks,
        label nCells,
        label nGeometry,
        label nLoads,
        scalar time,
        scalar worldTimeStep
    );

    //- Vs >= 0 and Vvoid = V - Vs in each cell of the restored mesh (V),
    //  sum of Vvoid > 0
    void checkVolumes(const scalarField& V) const;

private:

    fileName file_;     //!< the file read (for the messages)
    [[noreturn]] void bad(const std::string& what) const;
    [[noreturn]] void rangeError(const std::string& entry, scalar v, const char* rule) const;
};

} // End namespace poroDem
} // End namespace Foam

#endif
