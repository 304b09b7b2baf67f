// (h) darcyPressure's Laplacian (issue 17: assembled with its implicit part
// kept per mesh and the correction from the forces' gradient): the matrix
// equals fvm::laplacian(Dp, p)'s bit for bit (upper, diagonal, source,
// boundary coefficients) for a nonlinear p with a fixedValue patch, after p
// changes, after the mesh moves and after solves; gradP() equals
// fvc::grad(p) bit for bit each time.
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
    }
    mesh.movePoints(points0);
    rm(runTime.path()/runTime.constant()/"transportProperties");
    rm(runTime.timePath()/"p");
}

} // End namespace pmmTest
