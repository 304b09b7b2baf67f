// An exact restart of a World: everything that the next step reads and that
// is not set up from the input again, in three text files of one directory:
//   demParticles.dat  particles in storage order with ids, positions at t,
//                     velocities at t - dt/2, forces of the last step
//   demWalls.dat      wall positions, rates and the forces of the last step
//   demContacts.dat   time, step count, the neighbour list (reference
//                     positions, candidate pairs in list order) and the
//                     contact histories
// All values with 17 significant digits, so they read back exactly: a World
// set up from the same input (walls, contact laws, time step, controllers),
// restored with readRestart, continues bit-for-bit as the one that wrote
// the files. Controllers and couplings keep their own state (laboratory).
//
// A distributed run (World::communicator(), DomainCommunicator.hpp) writes
// one part per rank: rank k's directory (a path with the component
// `processor<k>`, OpenFOAM's layout) holds its owned particles in storage
// order, the list rows and wall contacts of those particles, and the walls
// (reduced over the ranks: the same on every rank). demParticles.dat's
// second line is the part header, `# part k of N, M particles in all
// parts`. readRestart of a part reads the N parts (processor0 ..
// processor<N-1>, the other components of the path the same) and joins
// them in rank order: the whole state as a serial run of the same particles
// would write it, which a distributed run then redistributes
// (DomainCommunicator::distribute; the same rank count gets its own
// particles back in their storage order). mergeRestartParts writes that
// whole state into one directory (poroDemReconstructState): a serial run
// continues from it.
#pragma once

#include "dem/World.hpp"

#include <string>

namespace dem
{
void writeRestart(const std::string& directory, const World& world);

// `world` must have its walls and no particles; the particles get `density`.
// Throws dem::Error naming the file on any inconsistency. Returns the time
// step of the run that wrote the files (the caller decides whether to use
// it: the time step is input, but an application that adjusted it, or
// printed it with fewer digits, continues exactly only with this value).
double readRestart(const std::string& directory, World& world, double density);

// True if `directory` holds the three files.
bool hasRestart(const std::string& directory);

// The part header of directory's demParticles.dat (parts = 0: a whole state).
struct RestartPart
{
    int part = 0, parts = 0;
    std::size_t total = 0;  // particles in all parts
};
RestartPart restartPart(const std::string& directory);

// The whole state of the parts that `directory` (one part's) belongs to,
// written into outDirectory in the serial format: demParticles.dat and
// demContacts.dat (demWalls.dat is the same in every part: copied from
// `directory`). Throws dem::Error naming the file on a missing part, a part
// of another time, step or run, or parts that do not add up to the count
// the header records. Returns the particle count.
std::size_t mergeRestartParts(const std::string& directory, const std::string& outDirectory);
}
