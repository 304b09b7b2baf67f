// The end of a distributed specimen generation (Specimen.cpp): the whole
// specimen on every rank, in id order (every rank's owned balls, gathered),
// with the contact histories of their rows and wall contacts, which the
// next build of the list carries (as after a migration). Every value is
// its owner's: the same bits on every rank. Collective.
#pragma once

#include "dem/Communicator.hpp"
#include "dem/World.hpp"

namespace lab
{
void gatherWholeSpecimen(dem::World& world, const dem::Communicator& comm);
}
