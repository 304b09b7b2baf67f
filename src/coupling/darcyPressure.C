#include "darcyPressure.H"

#include "fvm.H"
#include <cmath>
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"

namespace Foam
{
namespace poroDem
{


namespace
{

const wordList transportEntries
{
    "permeability", "fluidBulkModulus", "rhoW", "g", "porosity"
};


const dictionary& checkedTransportProperties(const dictionary& dict)
{
    for (const entry& e : dict)
    {
        // '_' keywords are the user's variables for $macro expansion
        if (e.keyword().size() && e.keyword()[0] == '_') continue;
        if (!transportEntries.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << dict.name() << nl << "Valid entries are " << transportEntries
                << exit(FatalIOError);
        }
    }
    return dict;
}


//- dict.get<scalar>(key), stopping unless value > 0 (or >= 0 if zeroAllowed)
//  and value <= maxValue. The upper bounds are far beyond any soil and
//  water (they say so in the message) and keep the matrix coefficients and
//  residuals finite: 1e300 would overflow them into a floating-point trap.
scalar readPositive
(
    const dictionary& dict,
    const word& key,
    bool zeroAllowed,
    scalar maxValue,
    const char* unit
)
{
    const scalar value = dict.get<scalar>(key);
    if (!std::isfinite(value) || value < 0 || (!zeroAllowed && value == 0) || value > maxValue)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " is " << value << "; it must be "
            << (zeroAllowed ? "non-negative" : "positive") << " and at most "
            << maxValue << " " << unit << " (the physical range, with a wide margin)"
            << exit(FatalIOError);
    }
    return value;
}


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
    // Unknown entries are rejected before the first value is read
    permeability_
    (
        readPositive(checkedTransportProperties(transportProperties_), "permeability", true, 1e3, "m/s")
    ),
    fluidBulkModulus_(readPositive(transportProperties_, "fluidBulkModulus", false, 1e13, "Pa")),
    rhoW_(readPositive(transportProperties_, "rhoW", false, 1e5, "kg/m3")),
    g_(readPositive(transportProperties_, "g", false, 1e3, "m/s2")),
    Dp_("Dp", dimArea/(dimPressure*dimTime), permeability_/(rhoW_*g_)),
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
    )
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
    const dimensionedScalar Kf("Kf", dimPressure, fluidBulkModulus_);

    // (n/Kf)/deltaT: implicit Euler storage, p_old = p before this call
    const volScalarField::Internal storage(porosity_()/(Kf*dt));
    const volScalarField::Internal pOld(p_());

    fvScalarMatrix pEqn
    (
        fvm::Sp(storage, p_) - fvm::laplacian(Dp_, p_)
     ==
        storage*pOld - epsilonDot_()
    );

    return pEqn.solve();
}


} // End namespace poroDem
} // End namespace Foam
