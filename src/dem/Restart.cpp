#include "dem/Restart.hpp"
#include "dem/Error.hpp"
#include "dem/PackingIO.hpp"

#include <algorithm>
#include <fstream>

namespace dem
{
namespace
{
const char* const particleFile = "/demParticles.dat";
const char* const wallFile = "/demWalls.dat";
const char* const contactFile = "/demContacts.dat";
}

void writeRestart(const std::string& dir, const World& world)
{
    writeParticleStates(dir + particleFile, world.particles, world.time());
    writeWallStates(dir + wallFile, world.walls);
    writeContactStates(dir + contactFile, world);
}

double readRestart(const std::string& dir, World& world, double density)
{
    if (!world.particles.empty()) fail("readRestart: the world already has particles");
    const std::vector<ParticleState> states = readParticleStates(dir + particleFile);
    {
        std::vector<ParticleId> ids;
        ids.reserve(states.size());
        for (const auto& s : states) ids.push_back(s.id);
        std::sort(ids.begin(), ids.end());
        const auto twice = std::adjacent_find(ids.begin(), ids.end());
        if (twice != ids.end()) fail(dir, particleFile, ": particle id ", *twice, " appears twice");
        if (!ids.empty() && ids.front() < 0) fail(dir, particleFile, ": negative particle id ", ids.front());
    }
    // In file order: the storage order of the run that wrote it.
    Particles& p = world.particles;
    for (const auto& s : states)
    {
        const std::size_t i = p.addWithId(s.id, s.x, s.radius, density, s.v, s.omega);
        p.force[i] = s.force;
    }
    readWallStates(dir + wallFile, world.walls);
    const ContactStateFile c = readContactStates(dir + contactFile, world.walls);
    try
    {
        world.neighbours().restore(c.neighbours, p, world.walls.size());
    }
    catch (const Error& e)
    {
        fail(dir, contactFile, ": ", e.what());
    }
    world.setTime(c.time);
    world.setStepCount(c.steps);
    return c.timeStep;
}

bool hasRestart(const std::string& dir)
{
    for (const char* f : {particleFile, wallFile, contactFile})
        if (!std::ifstream(dir + f)) return false;
    return true;
}
}
