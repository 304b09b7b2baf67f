// Test-particleMeshMap: (c) uniform compression
#include "particleMeshMapTest.H"

namespace pmmTest
{

void compression(context& c)
{
Foam::fvMesh& mesh = c.mesh;
const Foam::boundBox& bb = c.bb;
    const Foam::scalar h = c.h;
std::mt19937_64& rng = c.rng;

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
}

} // End namespace pmmTest
