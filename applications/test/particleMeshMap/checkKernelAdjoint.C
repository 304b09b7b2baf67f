// Test-particleMeshMap: (g) pressureInterpolation kernel, the adjoint of the kernel deposit
#include "particleMeshMapTest.H"

namespace pmmTest
{

void kernelAdjoint(context& c)
{
    Foam::fvMesh& mesh = c.mesh;
    const Foam::Time& runTime = mesh.time();
    const Foam::scalar h = c.h, hMax = c.hMax;

    Info<< nl << "(g) pressureInterpolation kernel: F = -V_p grad(sum_c w_c p_c)" << nl;

    volScalarField p
    (
        IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    );
    volScalarField n
    (
        IOobject("porosity", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar("n", dimless, 0.4),
        calculatedFvPatchScalarField::typeName
    );
    // Balls of about a cell, many cut by the walls (their supports too)
    const scalar r = 0.4*h;
    dem::Particles particles = randomParticles(mesh, c.rng, 30, r, 0.5*r);

    // A uniform p loads no ball: sum_c grad w_c = grad 1 = 0
    {
        p.primitiveFieldRef() = 1e5;
        particleMeshMap map(mesh, mapDict("kernel", "buoyancy", "kernel"));
        scalarField Vs;
        map.solidVolume(particles, Vs);
        std::vector<dem::Vec3> F;
        map.fluidForces(p, n, particles, F);
        std::vector<double> pp;
        map.particlePressure(p, particles, pp);
        scalar errF = 0, errP = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            errF = max(errF, mag(toFoam(F[i]))/(sphereVolume(particles.radius[i])*1e5/h));
            errP = max(errP, mag(pp[i] - 1e5)/1e5);
        }
        check(errF < 1e-12, "kernel, uniform p: no force (max |F|/(V_p p/h))", errF, 1e-12);
        check(errP < 1e-14, "kernel, uniform p: particlePressure = p (relative)", errP, 1e-14);
    }

    // The adjoint: with a random cell field p, the buoyancy force on each
    // ball is minus the derivative of E = sum_c p_c Vs_c(x) with respect to
    // its centre (central differences of the mapping, step 1e-5 h)
    {
        forAll(p, celli) p[celli] = 1e5*(2*c.u01(c.rng) - 1);
        particleMeshMap map(mesh, mapDict("kernel", "buoyancy", "kernel"));
        scalarField Vs;
        map.solidVolume(particles, Vs);
        std::vector<dem::Vec3> F;
        map.fluidForces(p, n, particles, F);
        auto energy = [&](const dem::Particles& ps)
        {
            scalarField V;
            map.solidVolume(ps, V);
            scalar E = 0;
            forAll(V, celli) E += p[celli]*V[celli];
            return E;
        };
        const scalar delta = 1e-5*h;
        scalar err = 0, scale = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            vector dE(Zero);
            for (direction d = 0; d < 3; ++d)
            {
                dem::Particles plus = particles, minus = particles;
                plus.x[i][d] += delta;
                minus.x[i][d] -= delta;
                if (boundaryDistance(mesh, toFoam(plus.x[i])) <= 0 || boundaryDistance(mesh, toFoam(minus.x[i])) <= 0)
                {
                    dE = vector::max;
                    break;
                }
                dE[d] = (energy(plus) - energy(minus))/(2*delta);
            }
            if (dE == vector::max) continue;
            err = max(err, mag(toFoam(F[i]) + dE));
            scale = max(scale, mag(dE));
        }
        const scalar rel = scale > 0 ? err/scale : 1;
        check(rel < 1e-5, "kernel: F_i = -d(sum_c p_c Vs_c)/dx_i, random p (max error / max |F|)", rel, 1e-5);
    }

    // A linear p = p0 + G.x on balls well inside: the kernel interpolant's
    // gradient is G only to the kernel's first-moment error (Wendland weights
    // on a grid do not reproduce linear fields: measured 3.8 % on the uniform
    // box, 3.0 % sheared, 12 % graded); the darcy factor is 1/(1 - n) of the
    // kernel mean of n (uniform here)
    {
        const vector G(300, -200, 1000);
        p.primitiveFieldRef() = 1e5 + (mesh.C().primitiveField() & G);
        dem::Particles inner = randomParticles(mesh, c.rng, 30, r, 3*hMax);
        particleMeshMap map(mesh, mapDict("kernel", "darcy", "kernel"));
        scalarField Vs;
        map.solidVolume(inner, Vs);
        std::vector<dem::Vec3> F;
        map.fluidForces(p, n, inner, F);
        scalar err = 0;
        for (std::size_t i = 0; i < inner.size(); ++i)
        {
            const vector Fexp = -sphereVolume(inner.radius[i])*G/(1 - 0.4);
            err = max(err, mag(toFoam(F[i]) - Fexp)/mag(Fexp));
        }
        const scalar tol = c.uniformCells ? 0.1 : 0.25;
        check(err < tol, "kernel, linear p, interior balls: F = -V_p G/(1 - n) (max relative error)", err, tol);
    }

    // The forces and pressures over the candidates the deposit kept (the
    // balls where they were mapped) are those of a fresh scan bit for bit
    // (the same map after a deposit of the balls moved beyond the skin, 0.3 r)
    {
        forAll(p, celli) p[celli] = 1e5*(2*c.u01(c.rng) - 1);
        forAll(n, celli) n[celli] = 0.3 + 0.2*c.u01(c.rng);
        dem::Particles inner = randomParticles(mesh, c.rng, 30, r, 3*hMax), moved = inner;
        for (dem::Vec3& x : moved.x) x += dem::Vec3(0.3*r, -0.3*r, 0.3*r)/std::sqrt(3.0);
        particleMeshMap map(mesh, mapDict("kernel", "darcy", "kernel"));
        scalarField Vs;
        std::vector<dem::Vec3> Fkept, Fscan;
        std::vector<double> pkept, pscan;
        map.solidVolume(inner, Vs);
        map.fluidForces(p, n, inner, Fkept);
        map.particlePressure(p, inner, pkept);
        map.solidVolume(moved, Vs);
        map.fluidForces(p, n, inner, Fscan);
        map.particlePressure(p, inner, pscan);
        label differ = 0;
        for (std::size_t i = 0; i < inner.size(); ++i)
        {
            differ += !(Fkept[i] == Fscan[i]) || !(pkept[i] == pscan[i]);
        }
        check(differ == 0, "kernel: forces and pressures over the kept candidates = a fresh scan, bit for bit (balls differing)", differ, 0);
    }

    // Only with the kernel mapping
    {
        std::string msg;
        const bool ok = failsWith
        (
            [&](){ particleMeshMap map(mesh, mapDict("subParticle", "darcy", "kernel")); },
            wordList({"pressureInterpolation", "kernel", "needs mapping kernel", "subParticle"}), msg
        );
        check(ok, "pressureInterpolation kernel with mapping subParticle -> FatalIOError naming both", ok, 1);
    }
}

} // End namespace pmmTest
