// Plain-text particle files.
//   packing:  `x y z radius` per line, `#` starts a comment (input)
//   states:   one row per particle with id, position, radius, velocities,
//             forces (output; the foamIO layer turns it into lagrangian clouds)
#pragma once

#include "dem/Particles.hpp"
#include "dem/Walls.hpp"

#include <memory>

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
// (or a crash) never sees a half-written file. Full precision: the file is
// also a restart file.
void writeParticleStates(const std::string& path, const Particles& particles, double time);

// One row of a particle state file.
struct ParticleState
{
    ParticleId id;
    Vec3 x, v, omega;
    double radius;
};
// Reads a file written by writeParticleStates (errors name file and line).
std::vector<ParticleState> readParticleStates(const std::string& path);

// Wall states (name, position, rate), the walls' part of a restart.
void writeWallStates(const std::string& path, const std::vector<std::unique_ptr<Wall>>& walls);
// Sets position and rate of each wall named in the file; every wall of
// `walls` must be in it.
void readWallStates(const std::string& path, std::vector<std::unique_ptr<Wall>>& walls);
}
