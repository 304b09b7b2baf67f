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
// the whole state, gathered over the ranks, as a serial run of the same
// particles would: a serial run continues from it as from its own (the
// runs then differ by the order of their force sums), a distributed one reads it
// whole on every rank and keeps its part (DomainCommunicator::distribute,
// contact histories carried by ids; the lists rebuild at the first step).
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
}
