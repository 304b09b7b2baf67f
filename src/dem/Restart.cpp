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

namespace
{
// A distributed run (World::communicator()): the whole state, gathered on
// every rank, as a serial run of the same particles would write it: every
// owned particle, the reference positions of the owned ones, the pairs of
// owned rows (each pair once over the ranks) and the owned particles' wall
// contacts. reconstructPar copies it into the reconstructed times, a serial
// run continues from it, a parallel one redistributes it (DomainCommunicator).
void gatherState(const World& world, const Communicator& comm, Particles& all, NeighbourListState& s)
{
    const Particles& p = world.particles;
    const NeighbourListState own = world.neighbours().state(p);
    std::vector<double> b;
    auto put = [&b](const Vec3& a) { b.insert(b.end(), {a.x(), a.y(), a.z()}); };
    b.push_back(static_cast<double>(p.size()));
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        b.insert(b.end(), {static_cast<double>(p.id[i]), p.radius[i], p.density[i]});
        put(p.x[i]); put(p.v[i]); put(p.omega[i]); put(p.force[i]);
        put(own.valid ? own.referencePosition[i] : p.x[i]);
    }
    b.push_back(static_cast<double>(own.pairs.size()));
    for (const auto& pr : own.pairs)
    {
        b.insert(b.end(), {static_cast<double>(pr.a), static_cast<double>(pr.b)});
        put(pr.history.shear); put(pr.history.rolling);
    }
    b.push_back(static_cast<double>(own.wallPairs.size()));
    for (const auto& wp : own.wallPairs)
    {
        b.insert(b.end(), {static_cast<double>(wp.particle), static_cast<double>(wp.wall)});
        put(wp.history.shear); put(wp.history.rolling);
    }
    comm.gather(b);

    s = NeighbourListState{};
    s.valid = comm.min(own.valid ? 1.0 : 0.0) > 0.0;
    s.builds = own.builds;
    s.wallPositionReference = own.wallPositionReference;
    auto vec = [](const double* q) { return Vec3(q[0], q[1], q[2]); };
    const double* q = b.data();
    const double* end = b.data() + b.size();
    while (q < end)
    {
        const std::size_t n = static_cast<std::size_t>(*q++);
        for (std::size_t k = 0; k < n; ++k, q += 18)
        {
            const ParticleId id = static_cast<ParticleId>(q[0]);
            const std::size_t i = all.addWithId(id, vec(q + 3), q[1], q[2], vec(q + 6), vec(q + 9));
            all.force[i] = vec(q + 12);
            s.referenceId.push_back(id);
            s.referencePosition.push_back(vec(q + 15));
        }
        const std::size_t nPairs = static_cast<std::size_t>(*q++);
        for (std::size_t k = 0; k < nPairs; ++k, q += 8)
            s.pairs.push_back({static_cast<ParticleId>(q[0]), static_cast<ParticleId>(q[1]), {vec(q + 2), vec(q + 5)}});
        const std::size_t nWallPairs = static_cast<std::size_t>(*q++);
        for (std::size_t k = 0; k < nWallPairs; ++k, q += 8)
            s.wallPairs.push_back({static_cast<ParticleId>(q[0]), static_cast<Index>(q[1]), {vec(q + 2), vec(q + 5)}});
    }
    // grouped by wall, as the list keeps them
    std::stable_sort(s.wallPairs.begin(), s.wallPairs.end(),
                     [](const NeighbourListState::WallPair& a, const NeighbourListState::WallPair& b) { return a.wall < b.wall; });
    if (!s.valid) { s.referenceId.clear(); s.referencePosition.clear(); s.pairs.clear(); s.wallPairs.clear(); }
}
}

void writeRestart(const std::string& dir, const World& world)
{
    const Communicator* comm = world.communicator();
    if (comm && comm->ranks() > 1)
    {
        Particles all;
        NeighbourListState s;
        gatherState(world, *comm, all, s);
        writeParticleStates(dir + particleFile, all, world.time());
        writeWallStates(dir + wallFile, world.walls);
        writeContactStates(dir + contactFile, world, s);
        return;
    }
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
