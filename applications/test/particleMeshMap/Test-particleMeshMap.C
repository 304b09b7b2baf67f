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
    (g) pressureInterpolation kernel: a uniform p loads no ball (1e-12),
        the buoyancy force is minus the derivative of sum_c p_c Vs_c with
        respect to each centre (central differences, 1e-5), a linear p
        gives -V_p G/(1 - n) to the kernel's first-moment error (10 %
        on cells of equal volume, 25 % graded), refused without mapping kernel.
    (h) darcyPressure's Laplacian (kept per mesh, corrected with the
        forces' gradient) = fvm::laplacian's matrix bit for bit, and
        gradP() = fvc::grad(p), for a nonlinear p with a fixedValue patch,
        after p changes, after a mesh motion and after solves.
    Timing per call for 500 and 20000 particles (printed, not asserted;
    asserted: no octree search in warm calls).

\*---------------------------------------------------------------------------*/


#include "particleMeshMapTest.H"

using namespace pmmTest;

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

    context c{mesh, args, bb, h, hMax, uniformCells, rng, u01};
    conservation(c);
    smoothness(c);
    linearPressure(c);
    compression(c);
    errors(c);
    parts(c);
    kernelAdjoint(c);
    laplacian(c);
    timing(c);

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