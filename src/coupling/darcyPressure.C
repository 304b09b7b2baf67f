#include "darcyPressure.H"

#include "fvm.H"
#include <cmath>
#include "fvMatrices.H"
#include "fvc.H"
#include "linear.H"
#include "meshPointsEvent.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
namespace poroDem
{


namespace
{

//- Uniform porosity for the field constructor: the transportProperties
//  value, or (when <time>/porosity exists and will be read instead) 1.
scalar uniformPorosity(const fvMesh& mesh, const dictionary& dict)
{
    if (dict.found("porosity"))
    {
        const scalar n = dict.get<scalar>("porosity");
        if (!(n > 0 && n <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'porosity' in dictionary " << dict.name()
                << " is " << n << "; it must satisfy 0 < porosity <= 1"
                << exit(FatalIOError);
        }
        return n;
    }

    IOobject io
    (
        "porosity", mesh.time().timeName(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE
    );
    if (!io.typeHeaderOk<volScalarField>(true))
    {
        FatalIOErrorInFunction(dict)
            << "No porosity: give the entry 'porosity' in dictionary "
            << dict.name() << " or a field file " << io.objectPath()
            << exit(FatalIOError);
    }
    return 1;
}

} // End anonymous namespace


darcyPressure::darcyPressure(const fvMesh& mesh)
:
    mesh_(mesh),
    transportProperties_
    (
        IOobject
        (
            "transportProperties", mesh.time().constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    ),
    // The water (demIO::readWaterProperties: ranges checked, unknown
    // entries refused; porosity is this solver's own entry)
    water_(demIO::readWaterProperties(transportProperties_, true, {"porosity"})),
    Dp_("Dp", dimArea/(dimPressure*dimTime), water_.conductivity()),
    p_
    (
        IOobject
        (
            "p", mesh.time().timeName(), mesh,
            IOobject::MUST_READ, IOobject::AUTO_WRITE
        ),
        mesh
    ),
    porosity_
    (
        IOobject
        (
            "porosity", mesh.time().timeName(), mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("porosity", dimless, uniformPorosity(mesh, transportProperties_)),
        zeroGradientFvPatchScalarField::typeName
    ),
    epsilonDot_
    (
        IOobject
        (
            "epsilonDot", mesh.time().timeName(), mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    laplacian_(laplacianScheme())
{
    checkDimensions(p_, dimPressure);
    checkDimensions(porosity_, dimless);
    checkDimensions(epsilonDot_, dimless/dimTime);
    checkPorosity();
    checkMagnitude(p_, 1e12);
    checkMagnitude(epsilonDot_, 1e12);
}


void darcyPressure::checkMagnitude(const volScalarField& f, const scalar maxValue)
{
    // Finite and below maxValue in magnitude, boundary values included: the
    // solver squares and sums them, and OpenFOAM traps the overflow.
    auto check = [&](const scalarField& values, const word& where)
    {
        forAll(values, i)
        {
            if (!std::isfinite(values[i]) || mag(values[i]) > maxValue)
            {
                FatalErrorInFunction
                    << "Field " << f.objectPath() << ": value " << values[i] << " at " << where
                    << " " << i << " is not a finite number of magnitude at most " << maxValue
                    << " " << f.dimensions() << exit(FatalError);
            }
        }
    };
    check(f.primitiveField(), "cell");
    forAll(f.boundaryField(), patchi)
    {
        check(f.boundaryField()[patchi], "face of patch " + f.boundaryField()[patchi].patch().name() + ",");
    }
}


void darcyPressure::checkDimensions(const volScalarField& f, const dimensionSet& dims)
{
    if (f.dimensions() != dims)
    {
        FatalErrorInFunction
            << "Field " << f.objectPath() << " has dimensions " << f.dimensions()
            << "; expected " << dims
            << exit(FatalError);
    }
}


void darcyPressure::checkPorosity() const
{
    const scalarField& n = porosity_.primitiveField();
    forAll(n, celli)
    {
        if (!(n[celli] > 0 && n[celli] <= 1))
        {
            FatalErrorInFunction
                << "Porosity " << n[celli] << " of cell " << celli << " at "
                << mesh_.C()[celli] << " (field " << porosity_.objectPath()
                << ") is outside 0 < porosity <= 1"
                << exit(FatalError);
        }
    }
}


darcyPressure::laplacianKind darcyPressure::laplacianScheme() const
{
    // Gauss <interpolation of Dp: unused, Dp is uniform> <snGrad>
    const ITstream& is = mesh_.laplacianScheme("laplacian(" + Dp_.name() + ',' + p_.name() + ')');
    if (is.size() == 3 && is[0].isWord() && is[0].wordToken() == "Gauss" && is[2].isWord())
    {
        if (is[2].wordToken() == "corrected") return laplacianKind::corrected;
        if (is[2].wordToken() == "uncorrected") return laplacianKind::uncorrected;
    }
    return laplacianKind::general;
}


const volVectorField& darcyPressure::gradP() const
{
    const label points = meshPointsEvent(mesh_);
    if (!gradP_.valid() || points < 0 || points != gradPPoints_ || p_.eventNo() != gradPField_)
    {
        gradP_.reset(fvc::grad(p_).ptr());
        // Ours, not the registry's (fvc::grad registers each new one)
        gradP_->checkOut();
        gradPField_ = p_.eventNo();
        gradPPoints_ = points;
    }
    return gradP_();
}


tmp<fvScalarMatrix> darcyPressure::laplacianMatrix()
{
    if (laplacian_ == laplacianKind::general) return fvm::laplacian(Dp_, p_);
    return assembledLaplacian();
}


tmp<fvScalarMatrix> darcyPressure::assembledLaplacian()
{
    // gaussLaplacianScheme<scalar, scalar>::fvmLaplacian with a uniform
    // gamma (fvm::laplacian(Dp_, p_)): the same operations in the same
    // order, the mesh-only ones done once per mesh
    const label points = meshPointsEvent(mesh_);
    if (points < 0 || points != laplacianPoints_ || !gammaMagSf_.valid())
    {
        const surfaceScalarField Gamma
        (
            IOobject(Dp_.name(), p_.instance(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
            mesh_,
            Dp_
        );
        gammaMagSf_.reset(new surfaceScalarField(Gamma*mesh_.magSf()));
        gammaMagSf_->checkOut();
        lduMatrix m(mesh_);
        m.upper() = mesh_.nonOrthDeltaCoeffs().primitiveField()*gammaMagSf_().primitiveField();
        m.negSumDiag();
        laplacianUpper_ = m.upper();
        laplacianDiag_ = m.diag();
        laplacianPoints_ = points;
    }
    const surfaceScalarField& gammaMagSf = gammaMagSf_();
    const surfaceScalarField& deltaCoeffs = mesh_.nonOrthDeltaCoeffs();

    tmp<fvScalarMatrix> tfvm
    (
        new fvScalarMatrix(p_, deltaCoeffs.dimensions()*gammaMagSf.dimensions()*p_.dimensions())
    );
    fvScalarMatrix& fvm = tfvm.ref();
    fvm.upper() = laplacianUpper_;
    fvm.diag() = laplacianDiag_;

    // fvmLaplacianUncorrected's boundary coefficients (they follow p's
    // patch values)
    forAll(p_.boundaryField(), patchi)
    {
        const fvPatchScalarField& pvf = p_.boundaryField()[patchi];
        const fvsPatchScalarField& pGamma = gammaMagSf.boundaryField()[patchi];
        const fvsPatchScalarField& pDeltaCoeffs = deltaCoeffs.boundaryField()[patchi];
        if (pvf.coupled())
        {
            fvm.internalCoeffs()[patchi] = pGamma*pvf.gradientInternalCoeffs(pDeltaCoeffs);
            fvm.boundaryCoeffs()[patchi] = -pGamma*pvf.gradientBoundaryCoeffs(pDeltaCoeffs);
        }
        else
        {
            fvm.internalCoeffs()[patchi] = pGamma*pvf.gradientInternalCoeffs();
            fvm.boundaryCoeffs()[patchi] = -pGamma*pvf.gradientBoundaryCoeffs();
        }
    }

    if (laplacian_ == laplacianKind::corrected)
    {
        // correctedSnGrad<scalar>::fullGradCorrection with gradP()
        tmp<surfaceScalarField> tcorr
        (
            linear<vector>(mesh_).dotInterpolate(mesh_.nonOrthCorrectionVectors(), gradP())
        );
        if (mesh_.fluxRequired(p_.name()))
        {
            fvm.faceFluxCorrectionPtr() = new surfaceScalarField(gammaMagSf*tcorr());
            fvm.source() -= mesh_.V()*fvc::div(*fvm.faceFluxCorrectionPtr())().primitiveField();
        }
        else
        {
            fvm.source() -= mesh_.V()*fvc::div(gammaMagSf*tcorr())().primitiveField();
        }
    }
    return tfvm;
}


solverPerformance darcyPressure::solve(const scalar deltaT)
{
    if (!(deltaT > 0))
    {
        FatalErrorInFunction
            << "Fluid time step " << deltaT << " must be positive"
            << exit(FatalError);
    }
    checkPorosity();

    const dimensionedScalar dt("deltaT", dimTime, deltaT);
    const dimensionedScalar Kf("Kf", dimPressure, water_.fluidBulkModulus);

    // fvm::Sp(storage, p) - laplacian == storage*p_old - epsilonDot, with
    // storage = (n/Kf)/deltaT (implicit Euler, p_old = p before this call),
    // assembled in the Laplacian's own matrix: the operations of the
    // operators (Sp's diagonal V s less the Laplacian's, the Laplacian's
    // coefficients subtracted from Sp's zeros, the source plus V (s p_old -
    // epsilonDot)) in their order, without their temporaries
    tmp<fvScalarMatrix> tEqn(laplacianMatrix());
    fvScalarMatrix& pEqn = tEqn.ref();
    const scalar KfDt = (Kf*dt).value();
    const scalarField& V = mesh_.V().field();
    const scalarField& n = porosity_.primitiveField();
    const scalarField& pOld = p_.primitiveField();
    const scalarField& epsDot = epsilonDot_.primitiveField();
    scalarField& diag = pEqn.diag();
    scalarField& source = pEqn.source();
    forAll(diag, celli)
    {
        const scalar storage = n[celli]/KfDt;
        diag[celli] = V[celli]*storage - diag[celli];
        source[celli] = (0.0 - source[celli]) + V[celli]*(storage*pOld[celli] - epsDot[celli]);
    }
    if (pEqn.hasUpper())
    {
        scalarField& upper = pEqn.upper();
        forAll(upper, facei) upper[facei] = -upper[facei];
    }
    if (pEqn.hasLower())
    {
        scalarField& lower = pEqn.lower();
        forAll(lower, facei) lower[facei] = -lower[facei];
    }
    forAll(pEqn.internalCoeffs(), patchi)
    {
        scalarField& ic = pEqn.internalCoeffs()[patchi];
        forAll(ic, facei) ic[facei] = 0.0 - ic[facei];
        scalarField& bc = pEqn.boundaryCoeffs()[patchi];
        forAll(bc, facei) bc[facei] = 0.0 - bc[facei];
    }
    if (pEqn.faceFluxCorrectionPtr())
    {
        pEqn.faceFluxCorrectionPtr()->negate();
    }

    return solveMatrix(pEqn);
}


solverPerformance darcyPressure::solveMatrix(fvScalarMatrix& pEqn)
{
    // fvMatrix::solve() -> solveSegregatedOrCoupled(solverDict())
    const dictionary& controls = pEqn.solverDict();
    label maxIter = -1;
    if (controls.readIfPresent("maxIter", maxIter) && maxIter == 0)
    {
        return solverPerformance();
    }
    if (controls.lookupOrDefault<word>("type", "segregated") != "segregated")
    {
        return pEqn.solve(controls);
    }

    // solveSegregated: the boundary's diagonal and source added
    // (addBoundaryDiag, addBoundarySource without the coupled patches), the
    // solver, the diagonal restored, p's boundary values
    scalarField& saveDiag = saveDiag_;
    scalarField& totalSource = totalSource_;
    saveDiag = pEqn.diag();
    totalSource = pEqn.source();
    const lduAddressing& addr = pEqn.lduAddr();
    forAll(pEqn.internalCoeffs(), patchi)
    {
        const labelUList& faceCells = addr.patchAddr(patchi);
        const scalarField& c = pEqn.internalCoeffs()[patchi];
        forAll(faceCells, facei)
        {
            pEqn.diag()[faceCells[facei]] += c[facei];
        }
    }
    forAll(p_.boundaryField(), patchi)
    {
        if (p_.boundaryField()[patchi].coupled()) continue;
        const labelUList& faceCells = addr.patchAddr(patchi);
        const scalarField& c = pEqn.boundaryCoeffs()[patchi];
        forAll(faceCells, facei)
        {
            totalSource[faceCells[facei]] += c[facei];
        }
    }
    const lduInterfaceFieldPtrsList interfaces(p_.boundaryField().scalarInterfaces());
    usedOwnPcg_ = ownPcg_ && pcgDIC::applies(pEqn, interfaces, controls);
    solverPerformance perf =
        usedOwnPcg_
      ? pcg_.solve
        (
            p_.name(), pEqn, pEqn.boundaryCoeffs(), interfaces, controls,
            p_.primitiveFieldRef(), totalSource
        )
      : lduMatrix::solver::New
        (
            p_.name(),
            pEqn,
            pEqn.boundaryCoeffs(),
            pEqn.internalCoeffs(),
            interfaces,
            controls
        )->solve(p_.primitiveFieldRef(), totalSource);
    if (solverPerformance::debug)
    {
        perf.print(Info.masterStream(mesh_.comm()));
    }
    pEqn.diag() = saveDiag;
    p_.correctBoundaryConditions();
    return perf;
}


} // End namespace poroDem
} // End namespace Foam
