#include "dem/PackingIO.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>

namespace dem
{

namespace
{
// A double of a restart file: std::from_chars, exact (correctly rounded,
// subnormals included, so every value written with 17 digits reads back
// bit for bit) and independent of the locale; out of range is an error, and
// so are nan and inf, which from_chars accepts but no state ever holds.
struct Exact
{
    double& x;
};
std::istream& operator>>(std::istream& is, Exact&& e)
{
    std::string token;
    if (!(is >> token)) return is;
    const char* end = token.data() + token.size();
    const auto r = std::from_chars(token.data(), end, e.x);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(e.x)) is.setstate(std::ios::failbit);
    return is;
}
Exact exact(double& x) { return Exact{x}; }

// A count of a restart file: read as signed (an unsigned read of "-5" wraps
// to a huge number), negative refused by the caller.
struct Count
{
    long long& n;
};
std::istream& operator>>(std::istream& is, Count&& c)
{
    std::string token;
    if (!(is >> token)) return is;
    const char* end = token.data() + token.size();
    const auto r = std::from_chars(token.data(), end, c.n);
    if (r.ec != std::errc() || r.ptr != end) is.setstate(std::ios::failbit);
    return is;
}
Count count(long long& n) { return Count{n}; }

// Line reader of the state files: skips blank and '#' lines, counts lines
// for the messages (path:line: ...).
class LineReader
{
public:
    LineReader(const std::string& path, const char* kind) : path_(path), in_(path)
    {
        if (!in_) fail("cannot open ", kind, " file '", path, "'");
        in_.seekg(0, std::ios::end);
        size_ = static_cast<long long>(in_.tellg());
        in_.seekg(0);
    }
    // The next non-comment line as a stream, or nullptr at the end of the file.
    std::istringstream* tryNext()
    {
        std::string line;
        while (std::getline(in_, line))
        {
            ++lineNo_;
            if (line.empty() || line[0] == '#') continue;
            is_.clear();
            is_.str(line);
            return &is_;
        }
        return nullptr;
    }
    // The next non-comment line; fails at the end of the file.
    std::istringstream& next(const char* what)
    {
        if (std::istringstream* is = tryNext()) return *is;
        fail(path_, ": unexpected end of file, expected ", what);
    }
    // A `keyword count` line followed by `count` lines of `fields` numbers
    // each: a count that the rest of the file cannot hold (every number
    // takes at least two characters with its separator) is refused before
    // anything is allocated.
    std::size_t section(const char* keyword, int fields)
    {
        std::istringstream& is = next(keyword);
        std::string k;
        long long n = 0;
        if (!(is >> k >> count(n)) || k != keyword) bad(std::string("`") + keyword + " <count>`");
        if (n < 0) failHere(std::string(keyword) + " " + std::to_string(n) + ": a count cannot be negative");
        const long long pos = static_cast<long long>(in_.tellg());
        const long long left = pos < 0 ? 0 : size_ - pos;
        if (n > left/(2*fields))
            failHere(std::string(keyword) + " " + std::to_string(n) + ": the rest of the file (" +
                     std::to_string(left) + " bytes) cannot hold that many entries");
        return static_cast<std::size_t>(n);
    }
    // A non-negative whole number `key value` line.
    long long countEntry(const char* key)
    {
        std::istringstream& is = next(key);
        std::string k;
        long long n = 0;
        if (!(is >> k >> count(n)) || k != key) bad(std::string("`") + key + " <whole number>`");
        if (n < 0) failHere(std::string(key) + " " + std::to_string(n) + " cannot be negative");
        return n;
    }
    [[noreturn]] void bad(const std::string& expected) const { failHere("expected " + expected); }
    [[noreturn]] void failHere(const std::string& message) const
    {
        fail(path_, ":", lineNo_, ": ", message);
    }
    void history(std::istringstream& is, ContactHistory& h, const char* what)
    {
        if (!(is >> exact(h.shear.x()) >> exact(h.shear.y()) >> exact(h.shear.z())
                 >> exact(h.rolling.x()) >> exact(h.rolling.y()) >> exact(h.rolling.z())))
            bad(what);
    }

private:
    std::string path_;
    std::ifstream in_;
    std::istringstream is_;
    std::size_t lineNo_ = 0;
    long long size_ = 0;
};
}

std::vector<SphereSpec> readPacking(const std::string& path)
{
    std::ifstream in(path);
    if (!in) fail("cannot open packing file '", path, "'");
    std::vector<SphereSpec> spheres;
    std::string line;
    std::size_t lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream is(line);
        double v[4];
        int count = 0;
        while (count < 4 && is >> v[count]) ++count;
        if (count == 0 && is.eof()) continue;  // blank or comment line
        std::string rest;
        if (count < 4 || (is >> rest))
            fail(path, ":", lineNo, ": expected `x y z radius`, got '", line, "'");
        for (double c : v)
            if (!std::isfinite(c)) fail(path, ":", lineNo, ": non-finite number");
        if (!(v[3] > 0.0)) fail(path, ":", lineNo, ": radius must be positive, got ", v[3]);
        spheres.push_back({Vec3(v[0], v[1], v[2]), v[3]});
    }
    if (spheres.empty()) fail("packing file '", path, "' holds no particles");
    return spheres;
}

std::size_t addPacking(Particles& particles, const std::vector<SphereSpec>& spheres, double density)
{
    for (const auto& s : spheres) particles.add(s.x, s.radius, density);
    return spheres.size();
}

void writeParticleStates(const std::string& path, const Particles& p, double time, const std::string& note)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) fail("cannot write particle states to '", tmp, "'");
        out << "# poroDEM particle states, time " << std::setprecision(17) << time << '\n';
        if (!note.empty()) out << "# " << note << '\n';
        out << "# id x y z radius vx vy vz wx wy wz fx fy fz\n";
        out << std::setprecision(17);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            out << p.id[i];
            for (double c : {p.x[i].x(), p.x[i].y(), p.x[i].z(), p.radius[i],
                             p.v[i].x(), p.v[i].y(), p.v[i].z(),
                             p.omega[i].x(), p.omega[i].y(), p.omega[i].z(),
                             p.force[i].x(), p.force[i].y(), p.force[i].z()})
                out << ' ' << c;
            out << '\n';
        }
        if (!out) fail("error while writing particle states to '", tmp, "'");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '", tmp, "' to '", path, "'");
}

namespace
{
// Two particles at (almost) the same centre: no DEM step produces them and
// the contact normal of a zero distance is undefined. Sorted along x, each
// particle is compared with those within the tolerance in x after it.
void checkCoincident(const std::string& path, const std::vector<ParticleState>& states)
{
    std::vector<std::size_t> order(states.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return states[a].x.x() < states[b].x.x(); });
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        const ParticleState& a = states[order[k]];
        for (std::size_t l = k + 1; l < order.size(); ++l)
        {
            const ParticleState& b = states[order[l]];
            const double tol = 1e-9*(a.radius + b.radius);
            if (b.x.x() - a.x.x() > tol) break;
            if ((b.x - a.x).norm() > tol) continue;
            if (a.id == b.id) fail(path, ": particle id ", a.id, " appears twice");
            fail(path, ": particles ", a.id, " and ", b.id, " are at the same position (",
                 a.x.x(), " ", a.x.y(), " ", a.x.z(), ")");
        }
    }
}
}

std::vector<ParticleState> readParticleStates(const std::string& path, bool allowEmpty)
{
    LineReader r(path, "particle state");
    std::vector<ParticleState> states;
    while (std::istringstream* is = r.tryNext())
    {
        ParticleState s;
        double f[3];
        if (!(*is >> s.id >> exact(s.x.x()) >> exact(s.x.y()) >> exact(s.x.z()) >> exact(s.radius)
                  >> exact(s.v.x()) >> exact(s.v.y()) >> exact(s.v.z())
                  >> exact(s.omega.x()) >> exact(s.omega.y()) >> exact(s.omega.z())
                  >> exact(f[0]) >> exact(f[1]) >> exact(f[2])))
            r.bad("`id x y z radius vx vy vz wx wy wz fx fy fz`");
        s.force = Vec3(f[0], f[1], f[2]);
        if (!(s.radius > 0.0)) r.failHere("radius must be positive");
        states.push_back(s);
    }
    if (states.empty() && !allowEmpty) fail("particle state file '", path, "' holds no particles");
    checkCoincident(path, states);
    return states;
}

void writeWallStates(const std::string& path, const std::vector<std::unique_ptr<Wall>>& walls)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) fail("cannot write wall states to '", tmp, "'");
        out << "# name type position rate fx fy fz normalForce contacts"
               " (plane: offset along the normal; cylinder: radius; forces of the last step)\n"
            << std::setprecision(17);
        for (const auto& w : walls)
            out << w->name() << ' ' << w->type() << ' ' << w->position() << ' ' << w->rate() << ' '
                << w->force.x() << ' ' << w->force.y() << ' ' << w->force.z() << ' ' << w->normalForce << ' '
                << w->contacts << '\n';
        if (!out) fail("error while writing wall states to '", tmp, "'");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '", tmp, "' to '", path, "'");
}

void readWallStates(const std::string& path, std::vector<std::unique_ptr<Wall>>& walls)
{
    LineReader r(path, "wall state");
    std::vector<bool> found(walls.size(), false);
    const char* expected = "`name type position rate [fx fy fz normalForce contacts]`";
    while (std::istringstream* in = r.tryNext())
    {
        std::istringstream& is = *in;
        std::string name, type;
        double position, rate;
        if (!(is >> name >> type >> exact(position) >> exact(rate))) r.bad(expected + std::string(" (finite numbers)"));
        Vec3 force = Vec3::Zero();
        double normalForce = 0.0;
        long long contacts = 0;
        std::string more;
        if (is >> more)
        {
            std::istringstream rest(more + ' ' + std::string(std::istreambuf_iterator<char>(is), {}));
            if (!(rest >> exact(force.x()) >> exact(force.y()) >> exact(force.z()) >> exact(normalForce)
                       >> count(contacts)))
                r.bad(expected + std::string(" (finite numbers)"));
            if (contacts < 0) r.failHere("contacts " + std::to_string(contacts) + " cannot be negative");
        }
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (walls[w]->name() == name)
            {
                if (type != walls[w]->type())
                    r.failHere("wall " + name + " is a " + walls[w]->type() + ", not a " + type);
                walls[w]->setPosition(position);
                walls[w]->setRate(rate);
                walls[w]->force = force;
                walls[w]->normalForce = normalForce;
                walls[w]->contacts = static_cast<std::size_t>(contacts);
                found[w] = true;
            }
    }
    for (std::size_t w = 0; w < walls.size(); ++w)
        if (!found[w]) fail("wall state file '", path, "' has no entry for wall ", walls[w]->name());
}

}

namespace dem
{

namespace
{
void writeHistory(std::ostream& out, const ContactHistory& h)
{
    out << ' ' << h.shear.x() << ' ' << h.shear.y() << ' ' << h.shear.z()
        << ' ' << h.rolling.x() << ' ' << h.rolling.y() << ' ' << h.rolling.z() << '\n';
}

}

namespace
{
std::vector<std::string> namesOf(const std::vector<std::unique_ptr<Wall>>& walls)
{
    std::vector<std::string> names;
    for (const auto& w : walls) names.push_back(w->name());
    return names;
}

void writeContacts(const std::string& path, double time, std::uint64_t steps, double timeStep,
                   const NeighbourListState& s, const std::vector<std::string>& wallNames, const std::string& note)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) fail("cannot write contact states to '", tmp, "'");
        out << std::setprecision(17)
            << "# poroDEM contact state (restart): world time and step count, the neighbour list\n"
               "# (reference positions of its last build, candidate pairs in list order) and the\n"
               "# contact histories: tangential spring force and rolling moment on the first body\n";
        if (!note.empty()) out << "# " << note << '\n';
        out << "time " << time << '\n'
            << "steps " << steps << '\n'
            << "timeStep " << timeStep << '\n'
            << "valid " << (s.valid ? 1 : 0) << '\n'
            << "builds " << s.builds << '\n'
            << "# id x y z: positions at the last build\n"
            << "reference " << s.referenceId.size() << '\n';
        for (std::size_t k = 0; k < s.referenceId.size(); ++k)
        {
            const Vec3& x = s.referencePosition[k];
            out << s.referenceId[k] << ' ' << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
        }
        out << "# name position: wall positions at the last build\n"
            << "wallReference " << s.wallPositionReference.size() << '\n';
        for (std::size_t w = 0; w < s.wallPositionReference.size(); ++w)
            out << wallNames[w] << ' ' << s.wallPositionReference[w] << '\n';
        out << "# idA idB shear(x y z) rolling(x y z), idA < idB\n"
            << "pairs " << s.pairs.size() << '\n';
        for (const auto& p : s.pairs)
        {
            out << p.a << ' ' << p.b;
            writeHistory(out, p.history);
        }
        out << "# id wall shear(x y z) rolling(x y z)\n"
            << "wallPairs " << s.wallPairs.size() << '\n';
        for (const auto& p : s.wallPairs)
        {
            out << p.particle << ' ' << wallNames[p.wall];
            writeHistory(out, p.history);
        }
        if (!out) fail("error while writing contact states to '", tmp, "'");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '", tmp, "' to '", path, "'");
}
}

void writeContactStates(const std::string& path, const World& world)
{
    writeContactStates(path, world, world.neighbours().state(world.particles));
}

void writeContactStates(const std::string& path, const World& world, const NeighbourListState& s)
{
    writeContacts(path, world.time(), world.stepCount(), world.timeStep(), s, namesOf(world.walls), {});
}

void writeContactStates(const std::string& path, const ContactStateFile& f,
                        const std::vector<std::string>& wallNames, const std::string& note)
{
    writeContacts(path, f.time, f.steps, f.timeStep, f.neighbours, wallNames, note);
}

ContactStateFile readContactStates(const std::string& path, const std::vector<std::unique_ptr<Wall>>& walls)
{
    return readContactStates(path, namesOf(walls));
}

ContactStateFile readContactStates(const std::string& path, const std::vector<std::string>& walls)
{
    LineReader r(path, "contact state");
    ContactStateFile f;
    NeighbourListState& s = f.neighbours;
    auto keyValue = [&](const char* key, auto& value) {
        std::istringstream& is = r.next(key);
        std::string k;
        if (!(is >> k >> value) || k != key) r.bad(std::string("`") + key + " <value>`");
    };
    int valid = 0;
    {
        std::istringstream& is = r.next("time");
        std::string k;
        if (!(is >> k >> exact(f.time)) || k != "time") r.bad("`time <finite value>`");
    }
    f.steps = static_cast<std::uint64_t>(r.countEntry("steps"));
    {
        std::istringstream& is = r.next("timeStep");
        std::string k;
        if (!(is >> k >> exact(f.timeStep)) || k != "timeStep" || f.timeStep < 0.0)
            r.bad("`timeStep <finite value >= 0>`");
    }
    keyValue("valid", valid);
    if (valid != 0 && valid != 1) r.failHere("valid must be 0 or 1");
    s.builds = static_cast<std::size_t>(r.countEntry("builds"));
    s.valid = valid != 0;

    auto wallIndex = [&](const std::string& name) {
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (walls[w] == name) return static_cast<Index>(w);
        r.bad("the name of a wall of the scene, got '" + name + "'");
    };

    const std::size_t nRef = r.section("reference", 4);
    s.referenceId.resize(nRef);
    s.referencePosition.resize(nRef);
    for (std::size_t k = 0; k < nRef; ++k)
    {
        std::istringstream& is = r.next("a reference position");
        Vec3& x = s.referencePosition[k];
        if (!(is >> s.referenceId[k] >> exact(x.x()) >> exact(x.y()) >> exact(x.z()))) r.bad("`id x y z` (finite numbers)");
    }
    const std::size_t nWallRef = r.section("wallReference", 2);
    if (s.valid) s.wallPositionReference.assign(walls.size(), 0.0);
    std::vector<bool> found(walls.size(), false);
    for (std::size_t k = 0; k < nWallRef; ++k)
    {
        std::istringstream& is = r.next("a wall reference");
        std::string name;
        double position;
        if (!(is >> name >> exact(position))) r.bad("`name position` (finite)");
        const Index w = wallIndex(name);
        s.wallPositionReference[w] = position;
        found[w] = true;
    }
    if (s.valid)
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (!found[w]) fail(path, ": no wallReference entry for wall ", walls[w]);

    const std::size_t nPairs = r.section("pairs", 8);
    s.pairs.resize(nPairs);
    for (auto& p : s.pairs)
    {
        std::istringstream& is = r.next("a pair");
        if (!(is >> p.a >> p.b)) r.bad("`idA idB sx sy sz rx ry rz`");
        r.history(is, p.history, "`idA idB sx sy sz rx ry rz`");
    }
    const std::size_t nWallPairs = r.section("wallPairs", 8);
    s.wallPairs.resize(nWallPairs);
    for (auto& p : s.wallPairs)
    {
        std::istringstream& is = r.next("a particle-wall pair");
        std::string name;
        if (!(is >> p.particle >> name)) r.bad("`id wall sx sy sz rx ry rz`");
        p.wall = wallIndex(name);
        r.history(is, p.history, "`id wall sx sy sz rx ry rz`");
    }
    return f;
}

}
