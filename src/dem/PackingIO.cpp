#include "dem/PackingIO.hpp"
#include "dem/Error.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dem
{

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
    std::ifstream in(path);
    if (!in) fail("cannot open particle state file '", path, "'");
    std::vector<ParticleState> states;
    std::string line;
    std::size_t lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        ParticleState s;
        double f[3];
        if (!(is >> s.id >> s.x.x() >> s.x.y() >> s.x.z() >> s.radius
                 >> s.v.x() >> s.v.y() >> s.v.z() >> s.omega.x() >> s.omega.y() >> s.omega.z()
                 >> f[0] >> f[1] >> f[2]))
            fail(path, ":", lineNo, ": expected `id x y z radius vx vy vz wx wy wz fx fy fz`");
        if (!(s.radius > 0.0)) fail(path, ":", lineNo, ": radius must be positive");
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
        out << "# name type position rate (plane: offset along the normal; cylinder: radius)\n"
            << std::setprecision(17);
        for (const auto& w : walls)
            out << w->name() << ' ' << w->type() << ' ' << w->position() << ' ' << w->rate() << '\n';
        if (!out) fail("error while writing wall states to '", tmp, "'");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '", tmp, "' to '", path, "'");
}

void readWallStates(const std::string& path, std::vector<std::unique_ptr<Wall>>& walls)
{
    std::ifstream in(path);
    if (!in) fail("cannot open wall state file '", path, "'");
    std::vector<bool> found(walls.size(), false);
    std::string line;
    std::size_t lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        std::string name, type;
        double position, rate;
        if (!(is >> name >> type >> position >> rate))
            fail(path, ":", lineNo, ": expected `name type position rate`");
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (walls[w]->name() == name)
            {
                if (type != walls[w]->type())
                    fail(path, ":", lineNo, ": wall ", name, " is a ", walls[w]->type(), ", not a ", type);
                walls[w]->setPosition(position);
                walls[w]->setRate(rate);
                found[w] = true;
            }
    }
    for (std::size_t w = 0; w < walls.size(); ++w)
        if (!found[w]) fail("wall state file '", path, "' has no entry for wall ", walls[w]->name());
}

}
