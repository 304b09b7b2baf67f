// Test-particleMeshMap: timing
#include "particleMeshMapTest.H"

namespace pmmTest
{

void timing(context& c)
{
Foam::fvMesh& mesh = c.mesh;
const Foam::argList& args = c.args;
const Foam::Time& runTime = c.mesh.time();
    const Foam::scalar h = c.h;
std::mt19937_64& rng = c.rng;
std::uniform_real_distribution<double>& u01 = c.u01;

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
}

} // End namespace pmmTest
