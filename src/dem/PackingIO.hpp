// Plain-text particle files.
//   packing:  `x y z radius` per line, `#` starts a comment (input)
//   states:   one row per particle with id, position, radius, velocities,
//             forces (output; the foamIO layer turns it into lagrangian clouds)
#pragma once

#include "dem/Particles.hpp"
#include "dem/Walls.hpp"
#include "dem/World.hpp"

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
// `note`, if not empty, is written as a comment line after the first (the
// part header of a distributed run's restart, Restart.hpp).
void writeParticleStates(const std::string& path, const Particles& particles, double time,
                         const std::string& note = {});

// One row of a particle state file.
struct ParticleState
{
    ParticleId id;
    Vec3 x, v, omega;
    double radius;
    Vec3 force = Vec3::Zero();  // of the last step
};
// Reads a file written by writeParticleStates (errors name file and line).
// An empty file is an error unless allowEmpty (a rank's part may hold none).
std::vector<ParticleState> readParticleStates(const std::string& path, bool allowEmpty = false);

// Wall states (name, position, rate, and the force, normal force and contact
// count of the last step, which the servo and the measurements read before
// the next step), the walls' part of a restart. Files with the first four
// columns only (older restarts) read with zero forces.
void writeWallStates(const std::string& path, const std::vector<std::unique_ptr<Wall>>& walls);
// Sets position and rate of each wall named in the file; every wall of
// `walls` must be in it.
void readWallStates(const std::string& path, std::vector<std::unique_ptr<Wall>>& walls);

// Neighbour list and contact histories (NeighbourListState) plus the world's
// time and step count: the rest of an exact restart. Text, 17 significant
// digits (doubles round-trip exactly); walls by name. Errors name file and line.
struct ContactStateFile
{
    double time = 0.0;
    std::uint64_t steps = 0;
    double timeStep = 0.0;  // of the run that wrote it (0 if not set)
    NeighbourListState neighbours;
};
void writeContactStates(const std::string& path, const World& world);
// The same with another list state than the world's own (a distributed run's
// whole state, Restart.cpp); time, step count and walls from `world`.
void writeContactStates(const std::string& path, const World& world, const NeighbourListState& state);
// Walls are matched by name to `walls`.
ContactStateFile readContactStates(const std::string& path, const std::vector<std::unique_ptr<Wall>>& walls);
// The same by wall names (in world order): for tools that merge restart
// files without a scene (poroDemReconstructState).
ContactStateFile readContactStates(const std::string& path, const std::vector<std::string>& wallNames);
// Writes `f` (time, step count, time step, list state) with walls named
// by wallNames; `note` as in writeParticleStates.
void writeContactStates(const std::string& path, const ContactStateFile& f,
                        const std::vector<std::string>& wallNames, const std::string& note = {});
}
