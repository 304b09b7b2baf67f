// Plain-text particle files.
//   packing:  `x y z radius` per line, `#` starts a comment (input)
//   states:   one row per particle with id, position, radius, velocities,
//             forces (output; the foamIO layer turns it into lagrangian clouds)
#pragma once

#include "dem/Particles.hpp"

#include <string>
#include <vector>

namespace dem
{
struct SphereSpec
{
    Vec3 x;
    double radius;
};

// Throws dem::Error naming the file and line on any malformed entry.
std::vector<SphereSpec> readPacking(const std::string& path);

// Adds the spheres with the given density; returns how many were added.
std::size_t addPacking(Particles& particles, const std::vector<SphereSpec>& spheres, double density);

// Writes to `path` through a temporary file renamed at the end, so a reader
// (or a crash) never sees a half-written file.
void writeParticleStates(const std::string& path, const Particles& particles, double time);
}
