// Test-particleMeshMap: (a) conservation
#include "particleMeshMapTest.H"

namespace pmmTest
{

void conservation(context& c)
{
Foam::fvMesh& mesh = c.mesh;
    const Foam::scalar h = c.h;
std::mt19937_64& rng = c.rng;
std::uniform_real_distribution<double>& u01 = c.u01;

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
}

} // End namespace pmmTest
