#include "meshDarcyState.H"

#include "OSspecific.H"
#include "error.H"
#include "Pstream.H"

#include <charconv>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace Foam
{
namespace poroDem
{

const char* const meshDarcyState::fileName_ = "meshDarcyState";
const char* const meshDarcyState::wholeFileName_ = "meshDarcyStateWhole";


label meshDarcyState::ranksIn(const fileName& dir, const label fallback)
{
    std::ifstream in(dir/fileName_);
    std::string key;
    long long n = 0;
    if (!(in >> key)) return fallback;
    if (key != "ranks") return 1;
    return (in >> n) && n > 0 ? label(n) : fallback;
}


meshDarcyState meshDarcyState::gathered(const labelUList& addressing, const label nCells) const
{
    meshDarcyState w(*this);
    w.ranks = 1;
    const label nProcs = Pstream::nProcs();
    List<labelList> addr(nProcs);
    addr[Pstream::myProcNo()] = addressing;
    Pstream::gatherList(addr);
    for (scalarField* f : {&w.Vvoid, &w.Vs, &w.p, &w.epsilonDot})
    {
        List<scalarField> parts(nProcs);
        parts[Pstream::myProcNo()] = *f;
        Pstream::gatherList(parts);
        f->clear();
        if (!Pstream::master()) continue;
        f->setSize(nCells, 0);
        for (label r = 0; r < nProcs; ++r)
        {
            forAll(addr[r], i) (*f)[addr[r][i]] = parts[r][i];
        }
    }
    return w;
}


void meshDarcyState::restrictTo(const labelUList& addressing)
{
    for (scalarField* f : {&Vvoid, &Vs, &p, &epsilonDot, &VsSkeleton})
    {
        if (f->empty()) continue;
        scalarField part(addressing.size());
        forAll(addressing, i) part[i] = (*f)[addressing[i]];
        f->transfer(part);
    }
}


void meshDarcyState::bad(const std::string& what) const
{
    FatalErrorInFunction
        << "couplingModel meshDarcy: cannot continue from " << file_ << ": " << what.c_str()
        << exit(FatalError);
    std::abort();   // not reached
}


void meshDarcyState::rangeError(const std::string& entry, const scalar v, const char* rule) const
{
    std::ostringstream os;
    os << std::setprecision(17) << "entry " << entry << " = " << v << " " << rule;
    bad(os.str());
}


void meshDarcyState::write(const fileName& dir, const char* name) const
{
    mkDir(dir);
    std::ofstream os(dir/name);
    os  << std::setprecision(std::numeric_limits<double>::max_digits10);
    if (ranks > 1) os << "ranks " << ranks << '\n';
    os  << "lastUpdate " << lastUpdate << "\nfluidSteps " << fluidSteps
        << "\ncouplingInterval " << couplingInterval << "\ntimeStep " << timeStep
        << "\ngeometry";
    for (const scalar v : geometry) os << ' ' << v;
    os  << "\nwallGeometry";
    for (const scalar v : wallGeometry) os << ' ' << v;
    os  << '\n';
    auto field = [&os](const char* key, const scalarField& f)
    {
        os << key << ' ' << f.size() << '\n';
        for (const scalar v : f) os << v << '\n';
    };
    field("Vvoid", Vvoid);
    field("Vs", Vs);
    field("p", p);
    field("epsilonDot", epsilonDot);
    os  << "wallLoads " << wallLoads.size() << '\n';
    for (const fluidLoads::wallLoad& l : wallLoads)
    {
        os << l.force.x() << ' ' << l.force.y() << ' ' << l.force.z() << ' ' << l.normal << '\n';
    }
    os  << "particleForces " << forces.size() << '\n';
    for (std::size_t i = 0; i < forces.size(); ++i)
    {
        os << forceIds[i] << ' ' << forces[i].x() << ' ' << forces[i].y() << ' ' << forces[i].z() << '\n';
    }
    if (skeleton)
    {
        field("VsSkeleton", VsSkeleton);
        os  << "rattlers " << rattlers.size() << '\n';
        for (const dem::ParticleId id : rattlers) os << id << '\n';
    }
    if (!os.flush())
    {
        FatalErrorInFunction << "cannot write " << (dir/name) << exit(FatalError);
    }
}


void meshDarcyState::read
(
    const fileName& dir,
    const char* name,
    const bool anyRanks,
    const label nCells,
    const label nGeometry,
    const label nLoads,
    const scalar time,
    const scalar worldTimeStep
)
{
    file_ = dir/name;
    std::ifstream in(file_);
    if (!in && name == wholeFileName_)
    {
        bad("no such file: the state's parts are of a run on another number of ranks, and the whole"
            " mesh's state that such a run continues from is written by the master of a parallel run"
            " at every write time of a coupled stage (doc/parallel.md)");
    }
    if (!in) bad("no such file (written at every write time of a coupled stage)");
    in.seekg(0, std::ios::end);
    const std::streamoff fileSize = in.tellg();
    in.seekg(0);
    auto token = [&](const std::string& what)
    {
        std::string t;
        if (!(in >> t)) bad("unexpected end of file, expected " + what);
        return t;
    };
    auto expect = [&](const char* key)
    {
        const std::string k = token(std::string("'") + key + "'");
        if (k != key) bad(std::string("expected '") + key + "', read '" + k + "'");
    };
    auto number = [&](const std::string& what)
    {
        const std::string t = token(what);
        double v = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
        {
            bad(what + ": '" + t + "' is not a finite number");
        }
        return v;
    };
    auto count = [&](const std::string& what, const int fields)
    {
        const std::string t = token(what);
        long long n = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size()) bad(what + ": '" + t + "' is not a whole number");
        if (n < 0) bad(what + " " + t + " cannot be negative");
        const std::streamoff left = fileSize - in.tellg();
        if (fields > 0 && n > left/(2*fields))
        {
            bad(what + " " + t + ": the rest of the file (" + std::to_string(left) + " bytes) cannot hold that many");
        }
        return n;
    };
    auto sized = [&](const char* key, const std::size_t n)
    {
        expect(key);
        const long long m = count(std::string(key) + " count", 0);
        if (std::size_t(m) != n)
        {
            bad(std::string(key) + " has " + std::to_string(m) + " entries, expected " + std::to_string(n));
        }
    };
    auto field = [&](const char* key, scalarField& f)
    {
        sized(key, std::size_t(nCells));
        f.setSize(nCells);
        forAll(f, i) f[i] = number(std::string(key) + " of cell " + std::to_string(i));
    };

    // "ranks N" (a parallel run's part) or the serial state
    const std::string first = token("'ranks' or 'lastUpdate'");
    ranks = 1;
    if (first == "ranks")
    {
        ranks = label(count("ranks", 0));
        expect("lastUpdate");
    }
    else if (first != "lastUpdate")
    {
        bad("expected 'ranks' or 'lastUpdate', read '" + first + "'");
    }
    if (!anyRanks && ranks != Pstream::nProcs())
    {
        bad("it was written by a run on " + std::to_string(ranks) + " rank(s) (each with its part of the"
            " mesh), this run has " + std::to_string(Pstream::nProcs()) + ": a part continues on the number"
            " of ranks that wrote it, another number from " + wholeFileName_ + " (doc/parallel.md)");
    }
    lastUpdate = number("lastUpdate");
    expect("fluidSteps");
    fluidSteps = label(count("fluidSteps", 0));
    expect("couplingInterval");
    couplingInterval = label(count("couplingInterval", 0));
    expect("timeStep");
    timeStep = number("timeStep");
    expect("geometry");
    const bool cylinder = nGeometry == 3;
    geometry.setSize(nGeometry);
    for (scalar& v : geometry)
    {
        v = number(cylinder ? "geometry (radius bottom top)" : "geometry (lower and upper bound per axis)");
    }
    expect("wallGeometry");
    wallGeometry.setSize(nGeometry);
    for (scalar& v : wallGeometry)
    {
        v = number(cylinder ? "wallGeometry (radius bottom top)" : "wallGeometry (lower and upper bound per axis)");
    }
    // The state is of the restart time: its last fluid step is not later.
    if (lastUpdate > time + 1e-9*max(mag(time), worldTimeStep))
    {
        rangeError("lastUpdate", lastUpdate, "is later than the restart time");
    }
    if (couplingInterval < 1) rangeError("couplingInterval", couplingInterval, "must be at least 1");
    if (!(timeStep > 0)) rangeError("timeStep", timeStep, "must be positive");
    if (cylinder && !(geometry[0] > 0)) rangeError("geometry (radius)", geometry[0], "must be positive");
    if (cylinder && !(geometry[2] > geometry[1]))
    {
        rangeError("geometry (top)", geometry[2], "must be above the bottom");
    }
    for (label d = 0; d < nGeometry; d += 2)
    {
        // The walls' stretch is within meshStretchTolerance (<= 1 %) of the mesh's
        const scalar span = cylinder ? geometry[2] - geometry[1] : geometry[d + 1] - geometry[d];
        const scalar spanW = cylinder ? wallGeometry[2] - wallGeometry[1] : wallGeometry[d + 1] - wallGeometry[d];
        if (!(spanW > 0.98*span && spanW < 1.02*span))
        {
            rangeError("wallGeometry", spanW, "must span what geometry spans within 2 %");
        }
        if (cylinder) break;
    }
    if (cylinder && !(wallGeometry[0] > 0.98*geometry[0] && wallGeometry[0] < 1.02*geometry[0]))
    {
        rangeError("wallGeometry (radius)", wallGeometry[0], "must be the radius of geometry within 2 %");
    }
    field("Vvoid", Vvoid);
    field("Vs", Vs);
    field("p", p);
    field("epsilonDot", epsilonDot);

    sized("wallLoads", std::size_t(nLoads));
    wallLoads.assign(nLoads, fluidLoads::wallLoad());
    for (fluidLoads::wallLoad& l : wallLoads)
    {
        l.force.x() = number("wallLoads");
        l.force.y() = number("wallLoads");
        l.force.z() = number("wallLoads");
        l.normal = number("wallLoads");
    }
    expect("particleForces");
    const std::size_t n = std::size_t(count("particleForces", 4));
    forces.assign(n, dem::Vec3::Zero());
    forceIds.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        forceIds[i] = dem::ParticleId(count("particleForces id", 0));
        for (int k = 0; k < 3; ++k) forces[i][k] = number("particleForces");
    }
    if (skeleton)
    {
        field("VsSkeleton", VsSkeleton);
        forAll(VsSkeleton, i)
        {
            if (VsSkeleton[i] < 0) rangeError("VsSkeleton of cell " + std::to_string(i), VsSkeleton[i], "must be >= 0");
        }
        expect("rattlers");
        const std::size_t nr = std::size_t(count("rattlers", 1));
        rattlers.assign(nr, 0);
        for (dem::ParticleId& id : rattlers) id = dem::ParticleId(count("rattlers id", 0));
    }
}


void meshDarcyState::checkVolumes(const scalarField& V) const
{
    // Each cell's void is its volume less the solid in it (storageSource::
    // mapSolid) on the mesh of the last fluid step
    forAll(V, i)
    {
        if (Vs[i] < 0) rangeError("Vs of cell " + std::to_string(i), Vs[i], "must be >= 0");
        if (mag(Vvoid[i] + Vs[i] - V[i]) > 1e-6*V[i])
        {
            rangeError("Vvoid of cell " + std::to_string(i), Vvoid[i],
                       "must be the cell's volume less its solid volume Vs (V - Vs here)");
        }
    }
    if (!(gSum(Vvoid) > 0)) rangeError("Vvoid (sum over the cells)", gSum(Vvoid), "must be positive");
}

} // End namespace poroDem
} // End namespace Foam
