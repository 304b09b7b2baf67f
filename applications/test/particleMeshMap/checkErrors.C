// Test-particleMeshMap: (e) errors
#include "particleMeshMapTest.H"

namespace pmmTest
{

void errors(context& c)
{
Foam::fvMesh& mesh = c.mesh;
const Foam::boundBox& bb = c.bb;
    const Foam::scalar h = c.h;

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
}

} // End namespace pmmTest
