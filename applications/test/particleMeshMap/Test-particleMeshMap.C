/*---------------------------------------------------------------------------*\
Application
    Test-particleMeshMap

Description
    Checks of Foam::poroDem::particleMeshMap (src/coupling) on the mesh of
    the case (-case; tests/foam/particleMeshMap runs it on a uniform box, a
    graded box and a sheared box). Every check prints PASS/FAIL with its
    value and tolerance; the exit status is the number of failures (0 = ok).

    (a) conservation: sum of the cell solid volumes = total particle volume
        to 1e-10 relative, both methods, random spheres (many cut by walls),
        cell size / diameter = 0.3, 1, 3; the cached (walking) search gives
        the same map as a fresh one.
    (b) smoothness: one sphere moved across faces in steps of 1 % of d: the
        largest change of any cell's solid volume between two positions is
        < 10 % of V_p with subParticle (deposit cell), < 2 % with deposit
        cellPoint (and 10x smaller steps give < 0.2x the jump: continuous),
        and exactly V_p with cellCentre.
        kernel (Wendland C2): jump < 2 %, halving the step halves the
        largest jump and quarters the largest second difference (C2; the
        kinks of deposit cellPoint give 1/2, printed for comparison).
    (c) void volume under a uniform 1 % compression of mesh + particles:
        sum (Vvoid_new - Vvoid_old) = exact change of the mesh volume to
        1e-10 relative; the porosity of each cell follows the affine motion
        (n_new vs 1 - Vs_old/V_new): exactly with cellCentre; subParticle
        within 0.03 (deposit cellPoint, or h/d = 3); for deposit cell at
        h/d = 1 (one sample is ~0.8 % of a cell) mean < 0.01 and no cell
        changes by more than 10 sample weights; kernel exactly (to 1e-10)
        for h/d >= 1, where the supports scale with the cells; reported only
        for h/d = 0.3.
    (d) p = p0 + G.x: force on interior particles = -V_p G/(1-n) (darcy),
        -V_p G (buoyancy) to 1e-6 relative, porosity clamping, particle
        pressure, patchForce of uniform and linear p = p A to 1e-12.
    (e) errors: centre outside the mesh, unknown names and entries.
    (f) the parts on their own: particleCellLocator (walks = mesh.findCell,
        hints follow the ids of reordered particles without any search),
        solidVolumeKernel (weights >= 0, sum 1, within the supports),
        solidVolumeMap and particleFluidForce give exactly what
        particleMeshMap gives (all mappings; darcy x every interpolation).
    Timing per call for 500 and 20000 particles (printed, not asserted;
    asserted: no octree search in warm calls).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "particleMeshMap.H"
#include "particleCellLocator.H"
#include "solidVolumeKernel.H"
#include "solidVolumeMap.H"
#include "particleFluidForce.H"

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <utility>

using Foam::poroDem::particleMeshMap;

namespace
{

int nChecks = 0;
int nFailed = 0;

//- Record one assertion: ok, with the measured value and its tolerance
void check(bool ok, const std::string& what, double value, double tol)
{
    ++nChecks;
    if (!ok)
    {
        ++nFailed;
    }
    Info<< (ok ? "PASS  " : "FAIL  ") << what.c_str() << ": " << value
        << "  (tolerance " << tol << ")" << nl;
}

Foam::dictionary mapDict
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

Foam::scalar sphereVolume(Foam::scalar r)
{
    return 4.0/3.0*Foam::constant::mathematical::pi*r*r*r;
}

Foam::scalar totalVolume(const dem::Particles& particles)
{
    Foam::scalar V = 0;
    for (const double r : particles.radius)
    {
        V += sphereVolume(r);
    }
    return V;
}

dem::Vec3 toDem(const Foam::point& p)
{
    return dem::Vec3(p.x(), p.y(), p.z());
}

Foam::point toFoam(const dem::Vec3& x)
{
    return Foam::point(x[0], x[1], x[2]);
}

//- Distance from p to the boundary of a convex mesh (> 0 inside)
Foam::scalar boundaryDistance(const Foam::fvMesh& mesh, const Foam::point& p)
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
dem::Particles randomParticles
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

Foam::scalar sumField(const Foam::scalarField& f)
{
    Foam::scalar s = 0;
    for (const Foam::scalar v : f)
    {
        s += v;
    }
    return s;
}

Foam::scalar maxAbsDiff(const Foam::scalarField& a, const Foam::scalarField& b)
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
bool failsWith(F f, const Foam::wordList& words, std::string& message)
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

Foam::label unitSampleCount(const particleMeshMap& map)
{
    return Foam::max(Foam::label(1), map.unitSamples().size());
}

const Foam::wordList methods({"cellCentre", "subParticle", "subParticleCellPoint", "kernel"});

//- Largest change of any cell's Vs (/V_p) between successive positions of
//  one sphere moved along dir in steps ds, and the largest second difference
//  |Vs(k+1) - 2 Vs(k) + Vs(k-1)|/V_p, over the path [c0 - L dir, c0 + L dir]
std::pair<Foam::scalar, Foam::scalar> pathJumps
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

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote("Checks of poroDem::particleMeshMap on the case's mesh");
    argList::addBoolOption("noTiming", "skip the timing of 500 / 20000 particles");
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const boundBox bb = mesh.bounds();
    const scalar h = std::cbrt(gAverage(mesh.V()));
    const scalar hMax = std::cbrt(gMax(mesh.V()));
    const bool uniformCells = gMax(mesh.V())/gMin(mesh.V()) - 1 < 1e-9;
    Info<< nl << "Mesh: " << mesh.nCells() << " cells, bounds " << bb
        << ", mean cell size h = " << h << ", largest " << hMax
        << (uniformCells ? " (uniform cells)" : " (graded)") << nl << endl;

    std::mt19937_64 rng(20261212);
    std::uniform_real_distribution<double> u01(0, 1);

    // (a) Conservation ------------------------------------------------------
    Info<< "(a) conservation" << nl;
    for (const scalar ratio : {0.3, 1.0, 3.0})   // cell size / particle diameter
    {
        const scalar r = 0.5*h/ratio;
        dem::Particles particles = randomParticles(mesh, rng, 300, r, 0.3*r);
        const scalar Vp = totalVolume(particles);

        for (const word& m : methods)
        {
            particleMeshMap map(mesh, mapDict(m));
            scalarField Vs;
            map.solidVolume(particles, Vs);
            const scalar err = mag(sumField(Vs) - Vp)/Vp;
            check
            (
                err < 1e-10,
                "sum Vs = sum V_p, " + m + ", h/d = " + std::to_string(ratio)
              + " (relative error)", err, 1e-10
            );
            if (m == "subParticle" || m == "subParticleCellPoint")
            {
                const label nOut = map.statistics().outsideSamples;
                check(nOut > 0, "samples outside the mesh exercised (count)", nOut, 1);
            }

            // Move the spheres a little, reorder them: cached walk = fresh map
            for (auto& x : particles.x)
            {
                x += 0.05*r*dem::Vec3(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5);
            }
            std::vector<std::size_t> order(particles.size());
            for (std::size_t i = 0; i < order.size(); ++i)
            {
                order[i] = order.size() - 1 - i;
            }
            particles.reorder(order);
            map.resetStatistics();
            map.solidVolume(particles, Vs);
            particleMeshMap fresh(mesh, mapDict(m));
            scalarField VsFresh;
            fresh.solidVolume(particles, VsFresh);
            const scalar d = maxAbsDiff(Vs, VsFresh)/sphereVolume(r);
            check(d < 1e-12, "cached search = fresh search, " + m + " (max |dVs|/V_p)", d, 1e-12);

            check
            (
                map.statistics().globalSearches == 0,
                "no octree search after a small move + reorder, " + m + " (count)",
                map.statistics().globalSearches, 0
            );

            // The masked map (meshDarcy's rattlers): every other particle
            // gives the map of those particles alone, a full mask the plain map
            {
                std::vector<char> half(particles.size());
                dem::Particles subset;
                for (std::size_t i = 0; i < particles.size(); ++i)
                {
                    half[i] = i % 2;
                    if (half[i]) subset.add(particles.x[i], particles.radius[i], 2650);
                }
                scalarField VsHalf, VsSubset, VsAll;
                map.solidVolume(particles, VsHalf, &half);
                particleMeshMap(mesh, mapDict(m)).solidVolume(subset, VsSubset);
                const scalar dSub = maxAbsDiff(VsHalf, VsSubset)/sphereVolume(r);
                check(dSub < 1e-12, "masked map = map of that subset, " + m + " (max |dVs|/V_p)", dSub, 1e-12);
                const std::vector<char> all(particles.size(), 1);
                map.solidVolume(particles, VsAll, &all);
                const scalar dAll = maxAbsDiff(VsAll, Vs)/sphereVolume(r);
                check(dAll < 1e-12, "full mask = plain map, " + m + " (max |dVs|/V_p)", dAll, 1e-12);
            }
        }
    }

    // (b) Smoothness --------------------------------------------------------
    Info<< nl << "(b) smoothness: one sphere crossing faces in steps of 0.01 d" << nl;
    const point c0 = bb.centre() + 0.123*h*vector(1, 0.77, 0.59);
    for (const scalar ratio : {0.3, 1.0, 3.0})
    {
        const scalar d = h/ratio;
        for (const vector& dir : {vector(1, 0, 0), vector(1, 0.7, 0.4)/mag(vector(1, 0.7, 0.4))})
        {
            const scalar L = 1.5*hMax;
            const label nSteps = label(std::ceil(2*L/(0.01*d)));
            for (const word& m : methods)
            {
                particleMeshMap map(mesh, mapDict(m));
                dem::Particles one;
                one.add(toDem(c0 - L*dir), 0.5*d, 2650);
                const scalar Vp = sphereVolume(0.5*d);
                scalarField VsPrev, Vs;
                map.solidVolume(one, VsPrev);
                scalar maxJump = 0;
                for (label k = 1; k <= nSteps; ++k)
                {
                    one.x[0] = toDem(c0 + (-L + k*0.01*d)*dir);
                    map.solidVolume(one, Vs);
                    maxJump = max(maxJump, maxAbsDiff(Vs, VsPrev)/Vp);
                    VsPrev = Vs;
                }
                const std::string what =
                    "max cell jump / V_p, " + m + ", h/d = " + std::to_string(ratio)
                  + ", direction " + (dir.y() == 0 ? "x" : "oblique");
                if (m == "subParticle")
                {
                    check(maxJump < 0.10, what, maxJump, 0.10);
                }
                else if (m == "subParticleCellPoint")
                {
                    check(maxJump < 0.02, what, maxJump, 0.02);

                    // Continuous: 10x smaller steps (same path), >= 5x
                    // smaller jumps
                    one.x[0] = toDem(c0 - L*dir);
                    map.solidVolume(one, VsPrev);
                    scalar maxJumpFine = 0;
                    const label nFine = std::min(nSteps, label(200));
                    for (label k = 1; k <= 10*nFine; ++k)
                    {
                        one.x[0] = toDem(c0 + (-L + k*0.001*d)*dir);
                        map.solidVolume(one, Vs);
                        maxJumpFine = max(maxJumpFine, maxAbsDiff(Vs, VsPrev)/Vp);
                        VsPrev = Vs;
                    }
                    check(maxJumpFine < 0.2*maxJump, what + ", steps of 0.001 d (< 0.2 x)", maxJumpFine, 0.2*maxJump);

                    // For comparison with kernel: C0 with kinks
                    const scalar Lk = std::min(L, 1.0*d);
                    const auto coarse = pathJumps(map, c0, dir, Lk, 0.5*d, 0.01*d);
                    const auto fine = pathJumps(map, c0, dir, Lk, 0.5*d, 0.005*d);
                    Info<< "INFO  " << what.c_str() << ": halving the step: jump x "
                        << fine.first/coarse.first << ", 2nd difference x "
                        << fine.second/coarse.second << nl;
                }
                else if (m == "kernel")
                {
                    check(maxJump < 0.02, what, maxJump, 0.02);

                    // Smooth (C2 weights): on the same path, halving the
                    // step halves the largest jump (first differences ~ ds)
                    // and quarters the largest second difference (~ ds^2; a
                    // kink, as in deposit cellPoint, gives ~ ds)
                    const scalar Lk = std::min(L, 1.0*d);
                    const auto coarse = pathJumps(map, c0, dir, Lk, 0.5*d, 0.01*d);
                    const auto fine = pathJumps(map, c0, dir, Lk, 0.5*d, 0.005*d);
                    const scalar rJump = fine.first/coarse.first;
                    const scalar rCurv = fine.second/coarse.second;
                    check(mag(rJump - 0.5) < 0.05, what + ": jump(0.005 d)/jump(0.01 d) = 1/2", rJump, 0.05);
                    check(mag(rCurv - 0.25) < 0.05, what + ": 2nd difference(0.005 d)/(0.01 d) = 1/4", rCurv, 0.05);
                }
                else
                {
                    check(mag(maxJump - 1) < 1e-12, what + " (= 1)", maxJump, 1e-12);
                }
            }
        }
    }

    // (d) Linear pressure field ---------------------------------------------
    Info<< nl << "(d) p = p0 + G.x" << nl;
    {
        const scalar p0 = 1e5;
        const vector G(300, -200, 1000);
        volScalarField p
        (
            IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh,
            dimensionedScalar(dimPressure, Zero),
            calculatedFvPatchScalarField::typeName
        );
        p.primitiveFieldRef() = p0 + (mesh.C().primitiveField() & G);
        forAll(p.boundaryField(), patchi)
        {
            p.boundaryFieldRef()[patchi] == p0 + (mesh.C().boundaryField()[patchi] & G);
        }

        volScalarField n
        (
            IOobject("porosity", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh,
            dimensionedScalar("n", dimless, 0.4),
            calculatedFvPatchScalarField::typeName
        );
        forAll(n, celli)
        {
            n[celli] = 0.3 + 0.2*(mesh.C()[celli].x() - bb.min().x())/bb.span().x();
        }

        // Interior particles (cells not touching the boundary)
        const scalar r = 0.3*h;
        dem::Particles particles = randomParticles(mesh, rng, 40, r, 1.5*hMax);

        // Two cells with n outside [0, maxPorosity]: clamped to 0.9 and 0
        particleMeshMap cellMap(mesh, mapDict("cellCentre", "darcy", "cell"));
        std::vector<double> ppCell;
        cellMap.particlePressure(p, particles, ppCell);   // locates the centres
        meshSearch search(mesh);
        const label cellHigh = search.findCell(toFoam(particles.x[0]));
        const label cellLow = search.findCell(toFoam(particles.x[1]));
        n[cellHigh] = 0.99;
        n[cellLow] = -0.2;

        for (const word& interp : wordList({"cell", "cellPoint", "faceGradient"}))
        {
            for (const word& model : wordList({"darcy", "buoyancy", "none"}))
            {
                particleMeshMap map(mesh, mapDict("subParticle", model, interp));
                std::vector<dem::Vec3> F;
                map.fluidForces(p, n, particles, F);
                scalar err = 0;
                for (std::size_t i = 0; i < particles.size(); ++i)
                {
                    const label celli = search.findCell(toFoam(particles.x[i]));
                    const scalar nc = min(max(n[celli], 0.0), 0.9);
                    const scalar factor =
                        model == "darcy" ? 1/(1 - nc) : (model == "buoyancy" ? 1 : 0);
                    const vector Fexp = -sphereVolume(particles.radius[i])*factor*G;
                    const scalar scale = sphereVolume(particles.radius[i])*mag(G);
                    err = max(err, mag(toFoam(F[i]) - Fexp)/scale);
                }
                check
                (
                    err < 1e-6,
                    "force " + model + ", " + interp + " (max |F - F_exact|/(V_p |G|))",
                    err, 1e-6
                );
            }

            // addParticleForces adds to the accumulator
            {
                particleMeshMap map(mesh, mapDict("subParticle", "buoyancy", interp));
                dem::Particles copy = particles;
                copy.force[2] = dem::Vec3(1, 2, 3);
                map.addParticleForces(p, n, copy);
                const vector expected =
                    vector(1, 2, 3) - sphereVolume(copy.radius[2])*G;
                const scalar err = mag(toFoam(copy.force[2]) - expected)/mag(expected);
                check(err < 1e-6, "addParticleForces adds F, " + word(interp) + " (relative)", err, 1e-6);
            }

            // Pressure at the centres
            {
                particleMeshMap map(mesh, mapDict("subParticle", "darcy", interp));
                std::vector<double> pp;
                map.particlePressure(p, particles, pp);
                scalar err = 0;
                for (std::size_t i = 0; i < particles.size(); ++i)
                {
                    const point x = toFoam(particles.x[i]);
                    const point xRef =
                        word(interp) == "cell" ? mesh.C()[search.findCell(x)] : x;
                    err = max(err, mag(pp[i] - (p0 + (G & xRef)))/(mag(G)*h));
                }
                // cellPoint (also faceGradient's p) is exact for a linear field only where the
                // inverse-distance point weights are symmetric (uniform cells)
                const scalar tol = (word(interp) != "cell" && !uniformCells) ? 0.02 : 1e-6;
                check
                (
                    err < tol,
                    "particlePressure, " + word(interp) + " (max |p - p_exact|/(|G| h))",
                    err, tol
                );
            }
        }

        // The odd-even mode p = +-1 from cell to cell along x, which the
        // central gradient fvc::grad (and so cellPoint) does not see:
        // faceGradient interpolates the face-normal gradients linearly
        // between the two x faces, g_x = (2 s/hx)(1 - 2 xi), s = p of the
        // cell, xi the fraction of the cell's width from its -x face
        bool axisAligned = true;       // every face normal along an axis
        for (const vector& S : mesh.faceAreas())
        {
            axisAligned = axisAligned && cmptMax(cmptMag(S)) > (1 - 1e-12)*mag(S);
        }
        if (uniformCells && axisAligned)
        {
            const scalar hx = bb.span().x()/std::round(bb.span().x()/h);
            volScalarField pOddEven("pOddEven", 0*p);
            forAll(pOddEven, celli)
            {
                const label ix = std::lround((mesh.C()[celli].x() - bb.min().x())/hx - 0.5);
                pOddEven[celli] = (ix % 2 == 0) ? 1 : -1;
            }
            pOddEven.correctBoundaryConditions();
            // Particles at a quarter of an interior cell's width from its -x
            // face, two cells away from the boundary (whose values are 0)
            dem::Particles quarter;
            std::vector<scalar> sign;
            for (std::size_t i = 0; i < particles.size(); ++i)
            {
                const point x = toFoam(particles.x[i]);
                const vector toMin = x - bb.min(), toMax = bb.max() - x;
                if (min(cmptMin(toMin), cmptMin(toMax)) < 2.5*hMax) continue;
                const label celli = search.findCell(x);
                dem::Vec3 xq = particles.x[i];
                xq.x() = mesh.C()[celli].x() - 0.25*hx;
                quarter.add(xq, particles.radius[i], 2650);
                sign.push_back(pOddEven[celli]);
            }
            particleMeshMap faceMap(mesh, mapDict("subParticle", "buoyancy", "faceGradient"));
            particleMeshMap pointMap(mesh, mapDict("subParticle", "buoyancy", "cellPoint"));
            std::vector<dem::Vec3> Fface, Fpoint;
            faceMap.fluidForces(pOddEven, n, quarter, Fface);
            pointMap.fluidForces(pOddEven, n, quarter, Fpoint);
            scalar errFace = 0, maxPoint = 0;
            for (std::size_t i = 0; i < quarter.size(); ++i)
            {
                const scalar scale = sphereVolume(quarter.radius[i])*2/hx;
                const vector Fexp(-sphereVolume(quarter.radius[i])*(2*sign[i]/hx)*0.5, 0, 0);
                errFace = max(errFace, mag(toFoam(Fface[i]) - Fexp)/scale);
                maxPoint = max(maxPoint, mag(toFoam(Fpoint[i]))/scale);
            }
            check(quarter.size() > 0, "odd-even p: interior particles (count)", quarter.size(), 1);
            check(errFace < 1e-9, "odd-even p: faceGradient force = -V_p (2 s/hx)(1 - 2 xi) at xi = 1/4 (max error/(V_p 2/hx))", errFace, 1e-9);
            check(maxPoint < 1e-9, "odd-even p: cellPoint force is blind to it (max |F|/(V_p 2/hx))", maxPoint, 1e-9);
        }

        // patchForce on the axis-aligned rectangular patches
        volScalarField pUniform("pUniform", 0*p + dimensionedScalar("p0", dimPressure, p0));
        forAll(mesh.boundaryMesh(), patchi)
        {
            const polyPatch& pp = mesh.boundaryMesh()[patchi];
            const vectorField nf(pp.faceAreas()/mag(pp.faceAreas()));
            for (direction k = 0; k < 3; ++k)
            {
                if (min(mag(nf.component(k))) < 1 - 1e-12)
                {
                    continue;
                }
                const pointField& pts = pp.localPoints();
                const boundBox pb(pts);
                const direction i1 = (k + 1) % 3, i2 = (k + 2) % 3;
                const scalar A = pb.span()[i1]*pb.span()[i2];
                vector nOut(Zero);
                nOut[k] = mag(pb.min()[k] - bb.max()[k]) < 1e-12 ? 1 : -1;

                const vector Fu = particleMeshMap::patchForce(pUniform, patchi);
                const scalar erru = mag(Fu - p0*A*nOut)/(p0*A);
                check(erru < 1e-12, "patchForce uniform p on " + pp.name() + " (relative)", erru, 1e-12);

                const vector Fl = particleMeshMap::patchForce(p, patchi);
                const scalar pMean = p0 + (G & pb.centre());
                const scalar errl = mag(Fl - pMean*A*nOut)/(pMean*A);
                check(errl < 1e-12, "patchForce linear p on " + pp.name() + " (relative)", errl, 1e-12);
            }
        }
    }

    // (c) Void volume under a uniform compression ---------------------------
    Info<< nl << "(c) uniform 1 % compression of mesh and particles" << nl;
    const pointField points0(mesh.points());
    for (const scalar ratio : {3.0, 1.0, 0.3})
    {
        const scalar r = 0.5*h/ratio;
        const label N = label(0.5*sumField(mesh.V())/sphereVolume(r)) + 1;
        // Spheres at most touching the walls (as in a DEM specimen)
        const dem::Particles particles0 = randomParticles(mesh, rng, N, r, 1.2*r);
        const scalar lambda = 0.99;
        const point c = bb.centre();

        for (const word& m : methods)
        {
            mesh.movePoints(points0);
            dem::Particles particles = particles0;
            particleMeshMap map(mesh, mapDict(m));
            scalarField VsOld, VsNew;
            map.solidVolume(particles, VsOld);
            const scalarField Vold(mesh.V());

            mesh.movePoints(c + lambda*(points0 - c));
            for (auto& x : particles.x)
            {
                x = toDem(c + lambda*(toFoam(x) - c));
            }
            map.solidVolume(particles, VsNew);
            const scalarField Vnew(mesh.V());

            const scalar dVoid = sumField(Vnew - VsNew) - sumField(Vold - VsOld);
            const scalar dExact = (pow3(lambda) - 1)*sumField(Vold);
            const scalar err = mag(dVoid - dExact)/mag(dExact);
            check
            (
                err < 1e-10,
                "sum dVvoid = dV_box, " + m + ", h/d = " + std::to_string(ratio)
              + " (relative error)", err, 1e-10
            );

            scalar dn = 0, dnMean = 0, dnAbs = 0, dVsMax = 0;
            forAll(Vnew, celli)
            {
                dVsMax = max(dVsMax, mag(VsNew[celli] - VsOld[celli]));
                const scalar nNew = 1 - VsNew[celli]/Vnew[celli];
                const scalar e = mag(nNew - (1 - VsOld[celli]/Vnew[celli]));
                dn = max(dn, e);
                dnMean += e/Vnew.size();
                dnAbs = max(dnAbs, mag(nNew - (1 - VsOld[celli]/Vold[celli])));
            }
            const std::string what =
                "cell porosity follows the affine motion, " + m
              + ", h/d = " + std::to_string(ratio)
              + " (max |n_new - (1 - Vs_old/V_new)|; mean "
              + std::to_string(dnMean) + ", max |n_new - n_old| "
              + std::to_string(dnAbs) + ")";
            // Reference 1 - Vs_old/V_new: the spheres move with the mesh but
            // keep their size, i.e. they grow by 1 % relative to the cells
            // (3 % in volume), so the true Vs of a cell shifts by up to ~3 %
            // of the solid in it. Exact for cellCentre (centres stay in
            // their cells under an affine map).
            if (m == "cellCentre")
            {
                check(dn < 1e-12, what, dn, 1e-12);
            }
            else if (m == "kernel" && min(map.kernelSupportRadius()) > std::cbrt(14.0)*1.2*r)
            {
                // Supports set by the cells (support h_c > 2.41 r_max in
                // every cell): every |x_c - x_p|/H_c and the V_c ratios are
                // invariant under a uniform scaling, so are the weights
                check(dn < 1e-10, what + ", supports of the cells", dn, 1e-10);
            }
            else if (ratio < 1)
            {
                // Cells smaller than the spheres: a cell inside a sphere
                // stays full (Vs = V_cell), the reference does not apply
                Info<< "INFO  " << what.c_str() << ": " << dn
                    << "  (not asserted: reference invalid for cells inside"
                    << " spheres";
                if (m != "kernel")
                {
                    Info<< "; one sample = "
                        << sphereVolume(r)/unitSampleCount(map)/gAverage(Vnew)
                        << " of a cell";
                }
                Info<< ")" << nl;
            }
            else if (m == "subParticleCellPoint" || m == "kernel" || ratio >= 3)
            {
                check(dn < 0.03, what, dn, 0.03);
            }
            else
            {
                // deposit cell, h/d = 1: one sample is ~0.8 % of a cell, the
                // worst of ~1000 cells sees several samples cross its faces:
                // assert the mean, and the worst cell in sample weights
                const scalar wMean = totalVolume(particles)/particles.size()/unitSampleCount(map);
                Info<< "INFO  " << what.c_str() << ": " << dn << nl;
                check(dnMean < 0.01, "  mean |n_new - (1 - Vs_old/V_new)|", dnMean, 0.01);
                check
                (
                    dVsMax/wMean <= 10,
                    "  max |Vs_new - Vs_old| of a cell in sample weights V_p/N",
                    dVsMax/wMean, 10
                );
            }

            // After the motion: the cached map = a fresh map
            particleMeshMap fresh(mesh, mapDict(m));
            scalarField VsFresh;
            fresh.solidVolume(particles, VsFresh);
            const scalar d = maxAbsDiff(VsNew, VsFresh)/sphereVolume(r);
            check(d < 1e-12, "moved mesh: cached = fresh map, " + m + " (max |dVs|/V_p)", d, 1e-12);
        }
    }
    mesh.movePoints(points0);

    // (e) Errors ------------------------------------------------------------
    Info<< nl << "(e) errors" << nl;
    {
        std::string msg;
        dem::Particles particles;
        for (int i = 0; i < 4; ++i)
        {
            particles.add(toDem(bb.centre()), 0.3*h, 2650);
        }
        particles.add(toDem(bb.max() + vector(h, h, h)), 0.3*h, 2650);   // id 4
        bool ok = failsWith
        (
            [&]()
            {
                particleMeshMap map(mesh, mapDict("subParticle"));
                scalarField Vs;
                map.solidVolume(particles, Vs);
            },
            wordList({"Particle", "id", "4", "outside"}), msg
        );
        check(ok, "centre outside the mesh -> FatalError naming the particle", ok, 1);
        Info<< "      message: " << msg.c_str() << nl;

        dictionary bad(mapDict("sph"));
        ok = failsWith([&](){ particleMeshMap map(mesh, bad); }, wordList({"cellCentre", "subParticle", "kernel"}), msg);
        check(ok, "unknown mapping -> FatalIOError listing the valid names", ok, 1);

        bad = mapDict("subParticle", "drag");
        ok = failsWith([&](){ particleMeshMap map(mesh, bad); }, wordList({"darcy", "buoyancy", "none"}), msg);
        check(ok, "unknown particleForce -> FatalIOError listing the valid names", ok, 1);

        bad = mapDict("subParticle");
        dictionary coeffs;
        coeffs.add("nPoints", 27);
        bad.add("subParticleCoeffs", coeffs);
        ok = failsWith([&](){ particleMeshMap map(mesh, bad); }, wordList({"nPoints", "shells", "pointsPerShell"}), msg);
        check(ok, "unknown entry in subParticleCoeffs -> FatalIOError listing the valid ones", ok, 1);

        bad = mapDict("kernel");
        dictionary kc;
        kc.add("width", 2);
        bad.add("kernelCoeffs", kc);
        ok = failsWith([&](){ particleMeshMap map(mesh, bad); }, wordList({"width", "support"}), msg);
        check(ok, "unknown entry in kernelCoeffs -> FatalIOError listing the valid ones", ok, 1);

        bad = mapDict("kernel");
        kc.clear();
        kc.add("support", 0.8);
        bad.add("kernelCoeffs", kc);
        ok = failsWith([&](){ particleMeshMap map(mesh, bad); }, wordList({"support", "0.8"}), msg);
        check(ok, "kernelCoeffs.support < 1 -> FatalIOError", ok, 1);
    }

    // (f) The parts of the map -----------------------------------------------
    Info<< nl << "(f) parts: cell locator, solid-volume mapping, fluid force" << nl;
    {
        using Foam::poroDem::particleCellLocator;
        using Foam::poroDem::solidVolumeKernel;
        using Foam::poroDem::solidVolumeMap;
        using Foam::poroDem::particleFluidForce;

        const scalar r = 0.3*h;
        dem::Particles particles = randomParticles(mesh, rng, 400, r, 0.3*r);

        // Locator: the walks find the octree's cells
        particleCellLocator locator(mesh);
        locator.locateAllCentres(particles);
        label mismatch = 0;
        std::vector<label> cellOfId(particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (locator.centreCell(i) != mesh.findCell(toFoam(particles.x[i])))
            {
                ++mismatch;
            }
            cellOfId[particles.id[i]] = locator.centreCell(i);
        }
        check(mismatch == 0, "locator: centre cells = mesh.findCell (mismatches)", mismatch, 0);

        // Reordered particles: the hints follow their ids (no walk, no octree)
        dem::Particles reversed;
        for (std::size_t k = particles.size(); k-- > 0; )
        {
            reversed.addWithId(particles.id[k], particles.x[k], particles.radius[k], 2650, dem::Vec3::Zero(), dem::Vec3::Zero());
        }
        locator.resetStatistics();
        locator.locateAllCentres(reversed);
        mismatch = 0;
        for (std::size_t i = 0; i < reversed.size(); ++i)
        {
            if (locator.centreCell(i) != cellOfId[reversed.id[i]])
            {
                ++mismatch;
            }
        }
        check(mismatch == 0, "locator: cells follow the ids after a reorder (mismatches)", mismatch, 0);
        const label searches = locator.statistics().walkSteps + locator.statistics().globalSearches;
        check(searches == 0, "locator: reordered hints need no walk step or octree search", searches, 0);

        // Kernel: normalised, non-negative weights within the supports
        solidVolumeKernel kernel(mesh, 2);
        kernel.update(r);
        scalar worstSum = 0, worstNeg = 0, worstReach = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const point x = toFoam(particles.x[i]);
            kernel.weigh(x, particles.radius[i], mesh.findCell(x));
            scalar sum = 0;
            for (std::size_t j = 0; j < kernel.cells().size(); ++j)
            {
                const label c = kernel.cells()[j];
                sum += kernel.weights()[j];
                worstNeg = max(worstNeg, -kernel.weights()[j]);
                const scalar H = max(kernel.supportRadius()[c], solidVolumeKernel::particleSupport*particles.radius[i]);
                worstReach = max(worstReach, mag(x - mesh.C()[c])/H);
            }
            worstSum = max(worstSum, mag(sum - 1));
        }
        check(worstSum < 1e-12, "kernel: weights sum to 1 (max |sum - 1|)", worstSum, 1e-12);
        check(worstNeg == 0, "kernel: no negative weight", worstNeg, 0);
        check(worstReach < 1, "kernel: every weighted cell within its support (max |x - C|/H)", worstReach, 1);

        // The parts on their own give what particleMeshMap gives
        for (const word& m : methods)
        {
            particleMeshMap map(mesh, mapDict(m));
            scalarField VsMap, VsPart;
            map.solidVolume(particles, VsMap);

            particleCellLocator own(mesh);
            solidVolumeMap::settings s;
            s.method = map.method();
            s.deposit = map.deposit();
            s.kernelSupport = map.kernelSupport();
            solidVolumeMap volume(mesh, own, s);
            volume.solidVolume(particles, VsPart, nullptr);
            const scalar d = maxAbsDiff(VsMap, VsPart);
            check(d == 0, "solidVolumeMap alone = particleMeshMap, " + m + " (max |dVs|)", d, 0);
        }
        {
            volScalarField p
            (
                IOobject("pParts", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
                mesh,
                dimensionedScalar("p0", dimPressure, 1e5),
                calculatedFvPatchScalarField::typeName
            );
            p.primitiveFieldRef() += 1e3*mesh.C().primitiveField().component(vector::Z);
            p.correctBoundaryConditions();
            volScalarField n("nParts", 0*p/dimensionedScalar("one", dimPressure, 1) + 0.4);
            for (const word& interp : wordList({"cell", "cellPoint", "faceGradient"}))
            {
                particleMeshMap map(mesh, mapDict("kernel", "darcy", interp));
                std::vector<dem::Vec3> Fmap, Fpart;
                map.fluidForces(p, n, particles, Fmap);
                particleCellLocator own(mesh);
                particleFluidForce force
                (
                    mesh, own, particleFluidForce::forceModel::darcy,
                    particleMeshMap::interpolationMethodNames[interp], 0.9
                );
                force.fluidForces(p, n, particles, Fpart);
                scalar d = 0;
                for (std::size_t i = 0; i < Fmap.size(); ++i)
                {
                    d = max(d, scalar((Fmap[i] - Fpart[i]).norm()));
                }
                check(d == 0, "particleFluidForce alone = particleMeshMap, darcy x " + interp + " (max |dF|)", d, 0);
            }
        }
    }

    // Timing ----------------------------------------------------------------
    if (!args.found("noTiming"))
    {
        Info<< nl << "Timing (" << mesh.nCells() << " cells; warm calls: every"
            << " particle moved by 0.005 d between calls)" << nl;
        using clock = std::chrono::steady_clock;
        const auto ms = [](clock::duration d)
        {
            return 1e3*std::chrono::duration<double>(d).count();
        };

        volScalarField p
        (
            IOobject("pT", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh,
            dimensionedScalar("p0", dimPressure, 1e5),
            calculatedFvPatchScalarField::typeName
        );
        p.primitiveFieldRef() += 1e3*mesh.C().primitiveField().component(vector::Z);
        volScalarField n("nT", 0*p/dimensionedScalar("one", dimPressure, 1) + 0.4);

        for (const label N : {label(500), label(20000)})
        {
            for (const scalar ratio : {3.0, 0.5})
            {
                const scalar r = 0.5*h/ratio;
                const dem::Particles particles0 = randomParticles(mesh, rng, N, r, 0.3*r);
                for (const word& m : methods)
                {
                    dem::Particles particles = particles0;
                    particleMeshMap map(mesh, mapDict(m));
                    scalarField Vs;
                    auto t0 = clock::now();
                    map.solidVolume(particles, Vs);
                    const double cold = ms(clock::now() - t0);

                    map.resetStatistics();
                    const int nCalls = 10;
                    clock::duration warm{}, warmMin = clock::duration::max();
                    for (int k = 0; k < nCalls; ++k)
                    {
                        for (auto& x : particles.x)
                        {
                            x += 0.01*r*dem::Vec3(u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5);
                        }
                        t0 = clock::now();
                        map.solidVolume(particles, Vs);
                        const clock::duration dt = clock::now() - t0;
                        warm += dt;
                        warmMin = std::min(warmMin, dt);
                    }
                    const particleMeshMap::searchStatistics s = map.statistics();

                    std::vector<dem::Vec3> F;
                    t0 = clock::now();
                    map.fluidForces(p, n, particles, F);
                    const double tForce = ms(clock::now() - t0);

                    Info<< "  N = " << N << ", h/d = " << ratio << ", " << m
                        << ": solidVolume cold " << cold << " ms, warm "
                        << ms(warm)/nCalls << " ms/call, fastest " << ms(warmMin)
                        << " ms (" << 1e6*ms(warmMin)/N << " ns/particle; spheres in"
                        << " one cell " << s.wholeInCell << ", samples "
                        << s.samples << ", walk steps " << s.walkSteps
                        << ", octree " << s.globalSearches << "); fluidForces "
                        << tForce << " ms" << nl;
                    check
                    (
                        s.globalSearches == 0,
                        "no octree search in warm calls (count)", s.globalSearches, 0
                    );
                }
            }
        }
    }

    Info<< nl << "Test-particleMeshMap: " << nChecks << " checks, " << nFailed
        << " failed" << nl << endl;

    // A plain `return 1` from main came out as exit code 0 here (OpenFOAM's
    // exit path): a failed check must stop with a FatalError (code 1)
    if (nFailed > 0)
    {
        FatalErrorInFunction
            << nFailed << " of " << nChecks << " checks failed" << exit(FatalError);
    }
    return 0;
}


// ************************************************************************* //
