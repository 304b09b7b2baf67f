#include "dem/Restart.hpp"
#include "dem/Error.hpp"
#include "dem/PackingIO.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace dem
{
namespace
{
const char* const particleFile = "/demParticles.dat";
const char* const wallFile = "/demWalls.dat";
const char* const contactFile = "/demContacts.dat";

std::vector<std::string> namesOf(const std::vector<std::unique_ptr<Wall>>& walls)
{
    std::vector<std::string> names;
    for (const auto& w : walls) names.push_back(w->name());
    return names;
}

// The last component of `dir` that is processor<k>: k and where it is;
// k = -1 if there is none (not a processor directory).
int processorOf(const std::string& dir, std::size_t& begin, std::size_t& end)
{
    end = dir.size();
    while (end > 0)
    {
        const std::size_t slash = dir.rfind('/', end - 1);
        begin = slash == std::string::npos ? 0 : slash + 1;
        const std::string c = dir.substr(begin, end - begin);
        if (c.size() > 9 && c.compare(0, 9, "processor") == 0
            && c.find_first_not_of("0123456789", 9) == std::string::npos)
            return std::stoi(c.substr(9));
        if (slash == std::string::npos) break;
        end = slash;
    }
    return -1;
}

// `dir` with its processor<k> component replaced by processor<j>.
std::string partDirectory(const std::string& dir, int j)
{
    std::size_t begin = 0, end = 0;
    processorOf(dir, begin, end);
    return dir.substr(0, begin) + "processor" + std::to_string(j) + dir.substr(end);
}

std::string partNote(const RestartPart& h)
{
    std::ostringstream os;
    os << "part " << h.part << " of " << h.parts << ", " << h.total << " particles in all parts"
       << " (a parallel run's restart state: one part per processor directory; poroDemReconstructState"
          " merges them for a serial run)";
    return os.str();
}

std::string describe(const RestartPart& h)
{
    if (h.parts == 0) return "a whole state (no part header)";
    std::ostringstream os;
    os << "part " << h.part << " of " << h.parts << ", " << h.total << " particles in all parts";
    return os.str();
}

// The whole state of a distributed run's parts, as gathered at write time
// until now (and as a serial run of the same particles writes it):
// particles, reference positions, pairs and wall pairs in rank order, the
// wall pairs grouped by wall as the list keeps them; time, step count, time
// step, build count and wall references of `dir`'s own part (each rank
// reads its own: the same rank count continues exactly).
struct Joined
{
    std::vector<ParticleState> particles;
    ContactStateFile contacts;
};

Joined joinParts(const std::string& dir, const std::vector<std::string>& wallNames)
{
    const std::string own = dir + particleFile;
    const RestartPart h = restartPart(dir);
    if (h.parts == 0) fail(own, ": not a part of a parallel run's restart state");
    std::size_t begin = 0, end = 0;
    const int processor = processorOf(dir, begin, end);
    if (processor < 0)
        fail(own, ": ", describe(h), " of a parallel run's restart state, not a whole state"
             " (reconstructPar copies processor0's part into <time>/uniform): merge the parts with"
             " poroDemReconstructState -time <time> (or -latestTime) before a serial run continues from it");
    if (processor != h.part)
        fail(own, ": ", describe(h), ", where part ", processor, " of ", h.parts, ", ", h.total,
             " particles in all parts is expected (its directory is processor", processor, "'s)");
    Joined J;
    NeighbourListState& s = J.contacts.neighbours;
    s.valid = true;
    struct Stamp { double time; std::uint64_t steps; std::string file; };
    std::vector<Stamp> stamps;
    for (int j = 0; j < h.parts; ++j)
    {
        const std::string d = partDirectory(dir, j);
        const std::string pf = d + particleFile, cf = d + contactFile;
        if (!std::ifstream(pf))
            fail(pf, ": missing, part ", j, " of the ", h.parts, " parts of the restart state that ", own, " belongs to");
        const RestartPart hj = restartPart(d);
        if (hj.parts != h.parts || hj.part != j || hj.total != h.total)
            fail(pf, ": ", describe(hj), ", where part ", j, " of ", h.parts, ", ", h.total,
                 " particles in all parts is expected (as ", own, " records): a part of another run");
        std::vector<ParticleState> states = readParticleStates(pf, true);
        ContactStateFile c = readContactStates(cf, wallNames);
        NeighbourListState& n = c.neighbours;
        if (n.valid && n.referenceId.size() != states.size())
            fail(cf, ": ", n.referenceId.size(), " reference positions for the ", states.size(),
                 " particles of ", pf);
        stamps.push_back({c.time, c.steps, cf});
        if (j == h.part)
        {
            J.contacts.time = c.time;
            J.contacts.steps = c.steps;
            J.contacts.timeStep = c.timeStep;
            s.builds = n.builds;
            s.wallPositionReference = n.wallPositionReference;
        }
        s.valid = s.valid && n.valid;
        J.particles.insert(J.particles.end(), states.begin(), states.end());
        s.referenceId.insert(s.referenceId.end(), n.referenceId.begin(), n.referenceId.end());
        s.referencePosition.insert(s.referencePosition.end(), n.referencePosition.begin(), n.referencePosition.end());
        s.pairs.insert(s.pairs.end(), n.pairs.begin(), n.pairs.end());
        s.wallPairs.insert(s.wallPairs.end(), n.wallPairs.begin(), n.wallPairs.end());
    }
    for (const Stamp& t : stamps)
        if (t.time != J.contacts.time || t.steps != J.contacts.steps)
            fail(t.file, ": time ", t.time, ", step ", t.steps, ", but ", dir, contactFile, " is at time ",
                 J.contacts.time, ", step ", J.contacts.steps, ": the parts are of different writes");
    if (J.particles.size() != h.total)
        fail(own, ": its ", h.parts, " parts hold ", J.particles.size(), " particles, its header records ",
             h.total, " (a part of another write, or an edited one)");
    if (J.particles.empty()) fail(own, ": the ", h.parts, " parts hold no particles");
    std::stable_sort(s.wallPairs.begin(), s.wallPairs.end(),
                     [](const NeighbourListState::WallPair& a, const NeighbourListState::WallPair& b) { return a.wall < b.wall; });
    if (!s.valid) { s.referenceId.clear(); s.referencePosition.clear(); s.pairs.clear(); s.wallPairs.clear(); }
    return J;
}

void checkIds(const std::string& file, const std::vector<ParticleState>& states)
{
    std::vector<ParticleId> ids;
    ids.reserve(states.size());
    for (const auto& s : states) ids.push_back(s.id);
    std::sort(ids.begin(), ids.end());
    const auto twice = std::adjacent_find(ids.begin(), ids.end());
    if (twice != ids.end()) fail(file, ": particle id ", *twice, " appears twice");
    if (!ids.empty() && ids.front() < 0) fail(file, ": negative particle id ", ids.front());
}

// The wall names of a demWalls.dat, in file (world) order.
std::vector<std::string> wallNamesIn(const std::string& path)
{
    std::ifstream in(path);
    if (!in) fail("cannot open wall state file '", path, "'");
    std::vector<std::string> names;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        std::string name;
        if (is >> name) names.push_back(name);
    }
    return names;
}
}

RestartPart restartPart(const std::string& dir)
{
    RestartPart h;
    std::ifstream in(dir + particleFile);
    std::string line;
    // (the header: the first comment lines)
    for (int k = 0; k < 3 && std::getline(in, line) && !line.empty() && line[0] == '#'; ++k)
    {
        int part = 0, parts = 0;
        unsigned long long total = 0;
        if (std::sscanf(line.c_str(), "# part %d of %d, %llu particles", &part, &parts, &total) == 3)
        {
            if (parts < 1 || part < 0 || part >= parts)
                fail(dir, particleFile, ": part header '", line, "' is not `# part k of N, M particles` with 0 <= k < N");
            h.part = part;
            h.parts = parts;
            h.total = static_cast<std::size_t>(total);
            break;
        }
    }
    return h;
}

void writeRestart(const std::string& dir, const World& world)
{
    const Communicator* comm = world.communicator();
    if (comm && comm->ranks() > 1)
    {
        // This rank's part: its owned particles, the rows and wall contacts
        // of those (each pair once over the ranks), the walls.
        const Particles& p = world.particles;
        NeighbourListState own = world.neighbours().state(p);
        ContactStateFile f;
        f.time = world.time();
        f.steps = world.stepCount();
        f.timeStep = world.timeStep();
        NeighbourListState& s = f.neighbours;
        s.valid = own.valid;
        s.builds = own.builds;
        s.wallPositionReference = std::move(own.wallPositionReference);
        s.referenceId.assign(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(p.size()));
        s.referencePosition.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) s.referencePosition[i] = own.valid ? own.referencePosition[i] : p.x[i];
        s.pairs = std::move(own.pairs);
        s.wallPairs = std::move(own.wallPairs);
        RestartPart h;
        h.part = comm->rank();
        h.parts = comm->ranks();
        h.total = static_cast<std::size_t>(comm->sum(static_cast<double>(p.size())) + 0.5);
        const std::string note = partNote(h);
        writeParticleStates(dir + particleFile, p, world.time(), note);
        writeWallStates(dir + wallFile, world.walls);
        writeContactStates(dir + contactFile, f, namesOf(world.walls), note);
        return;
    }
    writeParticleStates(dir + particleFile, world.particles, world.time());
    writeWallStates(dir + wallFile, world.walls);
    writeContactStates(dir + contactFile, world);
}

double readRestart(const std::string& dir, World& world, double density)
{
    if (!world.particles.empty()) fail("readRestart: the world already has particles");
    const bool parts = restartPart(dir).parts > 0;
    Joined J;
    if (parts) J = joinParts(dir, namesOf(world.walls));
    else J.particles = readParticleStates(dir + particleFile);
    checkIds(dir + particleFile + (parts ? " (with its other parts)" : ""), J.particles);
    // In file order: the storage order of the run that wrote it.
    Particles& p = world.particles;
    for (const auto& s : J.particles)
    {
        const std::size_t i = p.addWithId(s.id, s.x, s.radius, density, s.v, s.omega);
        p.force[i] = s.force;
    }
    readWallStates(dir + wallFile, world.walls);
    const ContactStateFile c = parts ? std::move(J.contacts) : readContactStates(dir + contactFile, world.walls);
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

std::size_t mergeRestartParts(const std::string& dir, const std::string& outDir)
{
    const std::vector<std::string> walls = wallNamesIn(dir + wallFile);
    const Joined J = joinParts(dir, walls);
    checkIds(dir + particleFile + " (with its other parts)", J.particles);
    // (density is not written: any value)
    Particles p;
    for (const auto& s : J.particles)
    {
        const std::size_t i = p.addWithId(s.id, s.x, s.radius, 1.0, s.v, s.omega);
        p.force[i] = s.force;
    }
    if (outDir != dir)
    {
        std::ifstream in(dir + wallFile, std::ios::binary);
        const std::string tmp = outDir + wallFile + ".tmp";
        {
            std::ofstream out(tmp, std::ios::binary);
            out << in.rdbuf();
            if (!out) fail("cannot write '", tmp, "'");
        }
        if (std::rename(tmp.c_str(), (outDir + wallFile).c_str()) != 0)
            fail("cannot rename '", tmp, "' to '", outDir, wallFile, "'");
    }
    writeParticleStates(outDir + particleFile, p, J.contacts.time);
    writeContactStates(outDir + contactFile, J.contacts, walls);
    return p.size();
}
}
