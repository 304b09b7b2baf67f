// Test-particleMeshMap: (f) the parts of the map
#include "particleMeshMapTest.H"

namespace pmmTest
{

void parts(context& c)
{
Foam::fvMesh& mesh = c.mesh;
const Foam::Time& runTime = c.mesh.time();
    const Foam::scalar h = c.h;
std::mt19937_64& rng = c.rng;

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
}

} // End namespace pmmTest
