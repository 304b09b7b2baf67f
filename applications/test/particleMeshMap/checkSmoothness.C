// Test-particleMeshMap: (b) smoothness
#include "particleMeshMapTest.H"

namespace pmmTest
{

void smoothness(context& c)
{
Foam::fvMesh& mesh = c.mesh;
const Foam::boundBox& bb = c.bb;
    const Foam::scalar h = c.h, hMax = c.hMax;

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
}

} // End namespace pmmTest
