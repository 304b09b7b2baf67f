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
        out << std::setprecision(10);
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

}
