// Shared by the files of Test-particleMeshMap (one file per group of
// checks): the check counters, helpers, and the context every group reads.
#ifndef particleMeshMapTest_H
#define particleMeshMapTest_H

#include "fvCFD.H"
#include "particleMeshMap.H"
#include "particleCellLocator.H"
#include "solidVolumeKernel.H"
#include "solidVolumeMap.H"
#include "particleFluidForce.H"
#include "dem/SphereGeometry.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <utility>

using Foam::poroDem::particleMeshMap;

namespace pmmTest
{


inline int nChecks = 0;
inline int nFailed = 0;

//- Record one assertion: ok, with the measured value and its tolerance
inline void check(bool ok, const std::string& what, double value, double tol)
{
    ++nChecks;
    if (!ok)
    {
        ++nFailed;
    }
    Info<< (ok ? "PASS  " : "FAIL  ") << what.c_str() << ": " << value
        << "  (tolerance " << tol << ")" << nl;
}

inline Foam::dictionary mapDict
(
    const Foam::word& mapping,
    const Foam::word& force = "darcy",
    const Foam::word& interpolation = "cellPoint"
)
{
    // "subParticleCellPoint" = subParticle with deposit cellPoint
    Foam::dictionary d;
    if (mapping == "subParticleCellPoint")
    {
        d.add("mapping", "subParticle");
        Foam::dictionary coeffs;
        coeffs.add("deposit", "cellPoint");
        d.add("subParticleCoeffs", coeffs);
    }
    else
    {
        d.add("mapping", mapping);
    }
    d.add("particleForce", force);
    d.add("pressureInterpolation", interpolation);
    return d;
}

inline Foam::scalar sphereVolume(Foam::scalar r)
{
    return dem::sphereVolume(r);   // the code's own (dem/SphereGeometry.hpp)
}

inline Foam::scalar totalVolume(const dem::Particles& particles)
{
    Foam::scalar V = 0;
    for (const double r : particles.radius)
    {
        V += sphereVolume(r);
    }
    return V;
}

inline dem::Vec3 toDem(const Foam::point& p)
{
    return dem::Vec3(p.x(), p.y(), p.z());
}

inline Foam::point toFoam(const dem::Vec3& x)
{
    return Foam::point(x[0], x[1], x[2]);
}

//- Distance from p to the boundary of a convex mesh (> 0 inside)
inline Foam::scalar boundaryDistance(const Foam::fvMesh& mesh, const Foam::point& p)
{
    const Foam::vectorField& Cf = mesh.faceCentres();
    const Foam::vectorField& Sf = mesh.faceAreas();
    Foam::scalar d = Foam::GREAT;
    for (Foam::label facei = mesh.nInternalFaces(); facei < mesh.nFaces(); ++facei)
    {
        d = Foam::min(d, ((Cf[facei] - p) & Sf[facei])/Foam::mag(Sf[facei]));
    }
    return d;
}

//- N random spheres of radius rMean*(0.8..1.2), centres at least margin
//  inside the mesh (margin < r: spheres cut by the walls)
inline dem::Particles randomParticles
(
    const Foam::fvMesh& mesh,
    std::mt19937_64& rng,
    Foam::label N,
    Foam::scalar rMean,
    Foam::scalar margin
)
{
    std::uniform_real_distribution<double> u(0, 1);
    const Foam::boundBox& bb = mesh.bounds();
    dem::Particles particles;
    while (Foam::label(particles.size()) < N)
    {
        const Foam::point p
        (
            bb.min().x() + u(rng)*bb.span().x(),
            bb.min().y() + u(rng)*bb.span().y(),
            bb.min().z() + u(rng)*bb.span().z()
        );
        if (boundaryDistance(mesh, p) > margin)
        {
            particles.add(toDem(p), rMean*(0.8 + 0.4*u(rng)), 2650);
        }
    }
    return particles;
}

inline Foam::scalar sumField(const Foam::scalarField& f)
{
    Foam::scalar s = 0;
    for (const Foam::scalar v : f)
    {
        s += v;
    }
    return s;
}

inline Foam::scalar maxAbsDiff(const Foam::scalarField& a, const Foam::scalarField& b)
{
    Foam::scalar d = 0;
    forAll(a, i)
    {
        d = Foam::max(d, Foam::mag(a[i] - b[i]));
    }
    return d;
}

//- Does running f() raise a FatalError whose message contains all of words?
template<class F>
inline bool failsWith(F f, const Foam::wordList& words, std::string& message)
{
    const bool prevE = Foam::FatalError.throwExceptions();
    const bool prevIO = Foam::FatalIOError.throwExceptions();
    bool thrown = false;
    try
    {
        f();
    }
    catch (const Foam::error& e)
    {
        thrown = true;
        message = e.message();
    }
    Foam::FatalError.throwExceptions(prevE);
    Foam::FatalIOError.throwExceptions(prevIO);
    if (!thrown)
    {
        message = "(no error)";
        return false;
    }
    for (const Foam::word& w : words)
    {
        if (message.find(w) == std::string::npos)
        {
            return false;
        }
    }
    return true;
}

inline Foam::label unitSampleCount(const particleMeshMap& map)
{
    return Foam::max(Foam::label(1), map.unitSamples().size());
}

inline const Foam::wordList methods({"cellCentre", "subParticle", "subParticleCellPoint", "kernel"});

//- Largest change of any cell's Vs (/V_p) between successive positions of
//  one sphere moved along dir in steps ds, and the largest second difference
//  |Vs(k+1) - 2 Vs(k) + Vs(k-1)|/V_p, over the path [c0 - L dir, c0 + L dir]
inline std::pair<Foam::scalar, Foam::scalar> pathJumps
(
    particleMeshMap& map,
    const Foam::point& c0,
    const Foam::vector& dir,
    Foam::scalar L,
    Foam::scalar r,
    Foam::scalar ds
)
{
    dem::Particles one;
    one.add(toDem(c0 - L*dir), r, 2650);
    const Foam::scalar Vp = sphereVolume(r);
    Foam::scalarField Vs, Vs1, Vs2;
    map.solidVolume(one, Vs2);
    Foam::scalar jump = 0, curv = 0;
    const Foam::label nSteps = Foam::label(std::ceil(2*L/ds));
    for (Foam::label k = 1; k <= nSteps; ++k)
    {
        one.x[0] = toDem(c0 + (-L + k*ds)*dir);
        map.solidVolume(one, Vs);
        jump = Foam::max(jump, maxAbsDiff(Vs, Vs2)/Vp);
        if (k >= 2)
        {
            forAll(Vs, celli)
            {
                curv = Foam::max(curv, Foam::mag(Vs[celli] - 2*Vs2[celli] + Vs1[celli])/Vp);
            }
        }
        Vs1 = Vs2;
        Vs2 = Vs;
    }
    return {jump, curv};
}

//- What every group of checks reads: the mesh, its sizes, the random stream
struct context
{
    Foam::fvMesh& mesh;
    const Foam::argList& args;
    Foam::boundBox bb;
    Foam::scalar h, hMax;
    bool uniformCells;
    std::mt19937_64& rng;
    std::uniform_real_distribution<double>& u01;
};

void conservation(context&);
void smoothness(context&);
void linearPressure(context&);
void compression(context&);
void laplacian(context&);
void errors(context&);
void parts(context&);
void timing(context&);
void kernelAdjoint(context&);

} // End namespace pmmTest

#endif
