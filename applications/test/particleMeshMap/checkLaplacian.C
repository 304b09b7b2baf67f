// (h) darcyPressure's Laplacian (issue 17: assembled with its implicit part
// kept per mesh and the correction from the forces' gradient): the matrix
// equals fvm::laplacian(Dp, p)'s bit for bit (upper, diagonal, source,
// boundary coefficients) for a nonlinear p with a fixedValue patch, after p
// changes, after the mesh moves and after solves; gradP() equals
// fvc::grad(p) bit for bit each time; darcyPressure's PCG with DIC gives
// OpenFOAM's p, residuals and iterations bit for bit.
#include "particleMeshMapTest.H"

#include "darcyPressure.H"
#include "fvm.H"
#include "fvc.H"
#include "OFstream.H"

namespace pmmTest
{

namespace
{
Foam::scalar maxDiff(const Foam::scalarField& a, const Foam::scalarField& b)
{
    if (a.size() != b.size()) return Foam::GREAT;
    Foam::scalar d = 0;
    forAll(a, i) d = Foam::max(d, Foam::mag(a[i] - b[i]) + (a[i] == b[i] ? 0 : Foam::VSMALL));
    return d;
}

Foam::scalar maxDiff(const Foam::vectorField& a, const Foam::vectorField& b)
{
    if (a.size() != b.size()) return Foam::GREAT;
    Foam::scalar d = 0;
    forAll(a, i) d = Foam::max(d, Foam::mag(a[i] - b[i]) + (a[i] == b[i] ? 0 : Foam::VSMALL));
    return d;
}

void compare(Foam::poroDem::darcyPressure& fluid, const std::string& when)
{
    using namespace Foam;
    const dimensionedScalar Dp("Dp", dimArea/(dimPressure*dimTime), fluid.conductivity());
    const tmp<fvScalarMatrix> tA(fluid.laplacianMatrix());
    const tmp<fvScalarMatrix> tB(fvm::laplacian(Dp, fluid.p()));
    const fvScalarMatrix& A = tA();
    const fvScalarMatrix& B = tB();
    scalar d = max(maxDiff(A.upper(), B.upper()), maxDiff(A.diag(), B.diag()));
    d = max(d, maxDiff(A.source(), B.source()));
    forAll(A.internalCoeffs(), patchi)
    {
        d = max(d, maxDiff(A.internalCoeffs()[patchi], B.internalCoeffs()[patchi]));
        d = max(d, maxDiff(A.boundaryCoeffs()[patchi], B.boundaryCoeffs()[patchi]));
    }
    check(d == 0, "darcyPressure Laplacian = fvm::laplacian bit for bit, " + when, d, 0);
    const tmp<volVectorField> g(fvc::grad(fluid.p()));
    const scalar dg = maxDiff(fluid.gradP().primitiveField(), g().primitiveField());
    check(dg == 0, "darcyPressure::gradP = fvc::grad(p) bit for bit, " + when, dg, 0);
}

void setP(Foam::poroDem::darcyPressure& fluid, const Foam::scalar a)
{
    using namespace Foam;
    volScalarField& p = fluid.p();
    const vectorField& C = p.mesh().C();
    forAll(C, i)
    {
        const vector x = C[i]/0.1;
        p.primitiveFieldRef()[i] = a*(1e3*sqr(x.x()) + 400*x.y()*x.z() - 250*x.z());
    }
    p.correctBoundaryConditions();
}

// darcyPressure's own PCG with DIC (pcgDIC) against OpenFOAM's
// lduMatrix::solver::New: the same p, residuals and iterations, bit for bit
void solvers(Foam::poroDem::darcyPressure& fluid)
{
    using namespace Foam;
    setP(fluid, 0.3);
    fluid.epsilonDot().primitiveFieldRef() = -2e-4;
    const scalarField p0(fluid.p().primitiveField());
    const solverPerformance own = fluid.solve(1e-3);
    const bool usedOwn = fluid.usedOwnPcg();
    const scalarField pOwn(fluid.p().primitiveField());
    fluid.p().primitiveFieldRef() = p0;
    fluid.p().correctBoundaryConditions();
    fluid.setOwnPcg(false);
    const solverPerformance foam = fluid.solve(1e-3);
    const bool usedFoam = !fluid.usedOwnPcg();
    fluid.setOwnPcg(true);
    check(usedOwn && usedFoam, "pcgDIC ran for PCG/DIC, lduMatrix::solver::New when switched off", 0, 0);
    const scalar d = maxDiff(pOwn, fluid.p().primitiveField());
    check(d == 0 && own.nIterations() > 1, "pcgDIC = OpenFOAM's PCG/DIC bit for bit: p (iterations "
          + std::to_string(own.nIterations()) + ")", d, 0);
    check
    (
        own.nIterations() == foam.nIterations() && own.initialResidual() == foam.initialResidual()
     && own.finalResidual() == foam.finalResidual() && own.solverName() == foam.solverName()
     && own.converged() == foam.converged(),
        "pcgDIC = OpenFOAM's PCG/DIC: iterations, residuals, name",
        mag(own.finalResidual() - foam.finalResidual()), 0
    );
}
}


void laplacian(context& c)
{
    using namespace Foam;
    fvMesh& mesh = c.mesh;
    Info<< "--- (h) darcyPressure's Laplacian ---" << nl;
    const Time& runTime = mesh.time();
    {
        OFstream os(runTime.path()/runTime.constant()/"transportProperties");
        os  << "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
            << "permeability 1e-6;\nfluidBulkModulus 2.1e9;\nrhoW 1000;\ng 9.81;\nporosity 0.4;\n";
    }
    {
        // zeroGradient but one drained (fixedValue) patch: boundary
        // coefficients of both kinds
        mkDir(runTime.timePath());
        OFstream os(runTime.timePath()/"p");
        os  << "FoamFile { version 2.0; format ascii; class volScalarField; object p; }\n"
            << "dimensions [1 -1 -2 0 0 0 0];\ninternalField uniform 0;\nboundaryField\n{\n"
            << "    \".*\" { type zeroGradient; }\n"
            << "    " << mesh.boundaryMesh()[0].name() << " { type fixedValue; value uniform 50; }\n}\n";
    }
    const pointField points0(mesh.points());
    {
        poroDem::darcyPressure fluid(mesh);
        setP(fluid, 1);
        compare(fluid, "nonlinear p");
        setP(fluid, -0.7);
        compare(fluid, "after p changed");
        mesh.movePoints(1.01*points0 + vector(0.002, 0, 0));
        compare(fluid, "after the mesh moved");
        fluid.epsilonDot().primitiveFieldRef() = 1e-4;
        for (int k = 0; k < 2; ++k) fluid.solve(1e-3);
        compare(fluid, "after two solves");
        solvers(fluid);
    }
    mesh.movePoints(points0);
    rm(runTime.path()/runTime.constant()/"transportProperties");
    rm(runTime.timePath()/"p");
}

} // End namespace pmmTest
