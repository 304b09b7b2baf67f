#include "dem/PackingIO.hpp"
#include "dem/Error.hpp"

#include <cmath>
#include <cstdio>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dem
{

namespace
{
// A double of a restart file: std::from_chars, exact (correctly rounded,
// subnormals included, so every value written with 17 digits reads back
// bit for bit) and independent of the locale; out of range is an error.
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
    if (r.ec != std::errc() || r.ptr != end) is.setstate(std::ios::failbit);
    return is;
}
Exact exact(double& x) { return Exact{x}; }

// Line reader of the state files: skips blank and '#' lines, counts lines
// for the messages (path:line: ...).
class LineReader
{
public:
    LineReader(const std::string& path, const char* kind) : path_(path), in_(path)
    {
        if (!in_) fail("cannot open ", kind, " file '", path, "'");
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
    // A `keyword count` line.
    std::size_t section(const char* keyword)
    {
        std::istringstream& is = next(keyword);
        std::string k;
        std::size_t n;
        if (!(is >> k >> n) || k != keyword) bad(std::string("`") + keyword + " <count>`");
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

void writeParticleStates(const std::string& path, const Particles& p, double time)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) fail("cannot write particle states to '", tmp, "'");
        out << "# poroDEM particle states, time " << std::setprecision(17) << time << '\n'
            << "# id x y z radius vx vy vz wx wy wz fx fy fz\n";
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

std::vector<ParticleState> readParticleStates(const std::string& path)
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
    if (states.empty()) fail("particle state file '", path, "' holds no particles");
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
        if (!(is >> name >> type >> exact(position) >> exact(rate))) r.bad(expected);
        Vec3 force = Vec3::Zero();
        double normalForce = 0.0;
        std::size_t contacts = 0;
        if (is >> exact(force.x()))
        {
            if (!(is >> exact(force.y()) >> exact(force.z()) >> exact(normalForce) >> contacts)) r.bad(expected);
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
                walls[w]->contacts = contacts;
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

void writeContactStates(const std::string& path, const World& world)
{
    const NeighbourListState s = world.neighbours().state(world.particles);
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) fail("cannot write contact states to '", tmp, "'");
        out << std::setprecision(17)
            << "# poroDEM contact state (restart): world time and step count, the neighbour list\n"
               "# (reference positions of its last build, candidate pairs in list order) and the\n"
               "# contact histories: tangential spring force and rolling moment on the first body\n"
            << "time " << world.time() << '\n'
            << "steps " << world.stepCount() << '\n'
            << "timeStep " << world.timeStep() << '\n'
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
            out << world.walls[w]->name() << ' ' << s.wallPositionReference[w] << '\n';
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
            out << p.particle << ' ' << world.walls[p.wall]->name();
            writeHistory(out, p.history);
        }
        if (!out) fail("error while writing contact states to '", tmp, "'");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '", tmp, "' to '", path, "'");
}

ContactStateFile readContactStates(const std::string& path, const std::vector<std::unique_ptr<Wall>>& walls)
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
        if (!(is >> k >> exact(f.time)) || k != "time") r.bad("`time <value>`");
    }
    keyValue("steps", f.steps);
    {
        std::istringstream& is = r.next("timeStep");
        std::string k;
        if (!(is >> k >> exact(f.timeStep)) || k != "timeStep") r.bad("`timeStep <value>`");
    }
    keyValue("valid", valid);
    keyValue("builds", s.builds);
    s.valid = valid != 0;

    auto wallIndex = [&](const std::string& name) {
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (walls[w]->name() == name) return static_cast<Index>(w);
        r.bad("the name of a wall of the scene, got '" + name + "'");
    };

    const std::size_t nRef = r.section("reference");
    s.referenceId.resize(nRef);
    s.referencePosition.resize(nRef);
    for (std::size_t k = 0; k < nRef; ++k)
    {
        std::istringstream& is = r.next("a reference position");
        Vec3& x = s.referencePosition[k];
        if (!(is >> s.referenceId[k] >> exact(x.x()) >> exact(x.y()) >> exact(x.z()))) r.bad("`id x y z`");
    }
    const std::size_t nWallRef = r.section("wallReference");
    if (s.valid) s.wallPositionReference.assign(walls.size(), 0.0);
    std::vector<bool> found(walls.size(), false);
    for (std::size_t k = 0; k < nWallRef; ++k)
    {
        std::istringstream& is = r.next("a wall reference");
        std::string name;
        double position;
        if (!(is >> name >> exact(position))) r.bad("`name position`");
        const Index w = wallIndex(name);
        s.wallPositionReference[w] = position;
        found[w] = true;
    }
    if (s.valid)
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (!found[w]) fail(path, ": no wallReference entry for wall ", walls[w]->name());

    const std::size_t nPairs = r.section("pairs");
    s.pairs.resize(nPairs);
    for (auto& p : s.pairs)
    {
        std::istringstream& is = r.next("a pair");
        if (!(is >> p.a >> p.b)) r.bad("`idA idB sx sy sz rx ry rz`");
        r.history(is, p.history, "`idA idB sx sy sz rx ry rz`");
    }
    const std::size_t nWallPairs = r.section("wallPairs");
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
