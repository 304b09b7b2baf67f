/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::darcyPressure

Description
    Excess pore pressure p of the water in a deforming granular skeleton on
    a background mesh (couplingModel meshDarcy, fluid part; doc/meshDarcy.md).
    Storage equation, implicit (Euler) in time:

        (n/Kf) (p - p_old)/deltaT - div((k/(rhoW g)) grad(p)) = -epsilonDot

    n           porosity of each cell (field `porosity`)
    Kf          bulk modulus of the water [Pa]
    k           hydraulic conductivity [m/s]; k/(rhoW g) [m2/(Pa s)]
    epsilonDot  volumetric strain rate of the skeleton, positive in
                expansion [1/s] (field `epsilonDot`)

    The time derivative is assembled with fvm::Sp rather than fvm::ddt:
    deltaT is the fluid step chosen by the caller (couplingInterval DEM steps
    when coupled), not runTime's deltaT, and p_old is simply p before the
    call. The Laplacian uses system/fvSchemes (`laplacian(Dp,p)`), the
    linear solver system/fvSolution's `p`.

    Cost (issue 17): with the scheme `Gauss <interpolation> corrected` or
    `uncorrected` (the tutorials'), the Laplacian's implicit part (face
    coefficients and diagonal) is kept while the mesh points do not move
    (their event number: fvMesh::movePoints), and its non-orthogonal
    correction takes gradP(), the gradient of p that the coupling's forces
    computed after the last solve (kept while neither p nor the points
    changed: their event numbers, as OpenFOAM's own gradient cache). The
    matrix is the one fvm::laplacian assembles, bit for bit; any other
    scheme is assembled by fvm::laplacian at every solve. The solver PCG
    with the preconditioner DIC (the tutorials') runs on work arrays kept
    here (pcgDIC: OpenFOAM's operations in their order, the same bits),
    without the per-solve construction of solver and preconditioner and
    their fields; any other solver, or a coupled patch, through
    lduMatrix::solver::New.

    constant/transportProperties (all required, unknown entries are errors):
    \verbatim
    permeability        1e-6;   // k [m/s], 0 <= k <= 1e3 (0: undrained)
    fluidBulkModulus    2.1e9;  // Kf [Pa], 0 < Kf <= 1e13
    rhoW                1000;   // [kg/m3], 0 < rhoW <= 1e5
    g                   9.81;   // [m/s2], 0 < g <= 1e3
    porosity            0.4;    // optional: uniform n when no <time>/porosity
    \endverbatim

    Fields (time directory, all written at write times):
        p           MUST_READ (finite, |p| <= 1e12 Pa); boundary conditions are ordinary patch types,
                    zeroGradient = impermeable, fixedValue = drained
        porosity    READ_IF_PRESENT, else the uniform transportProperties value;
                    0 < n <= 1 is checked at every solve
        epsilonDot  READ_IF_PRESENT, else zero

SourceFiles
    darcyPressure.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_darcyPressure_H
#define poroDem_darcyPressure_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "SolverPerformance.H"
#include "fvMatricesFwd.H"
#include "waterProperties.H"
#include "pcgDIC.H"

namespace Foam
{
namespace poroDem
{

class darcyPressure
{
    const fvMesh& mesh_;

    //- constant/transportProperties
    IOdictionary transportProperties_;

    //- The water: Kf, k, rhoW, g (demIO::readWaterProperties)
    demIO::waterProperties water_;

    //- k/(rhoW g): the coefficient of the Laplacian [m2/(Pa s)]
    dimensionedScalar Dp_;

    volScalarField p_;
    volScalarField porosity_;
    volScalarField epsilonDot_;

    //- The Laplacian's scheme, `Gauss <interpolation> uncorrected` or
    //  `corrected`: assembled here (general: by fvm::laplacian)
    enum class laplacianKind { general, uncorrected, corrected };
    laplacianKind laplacian_;

    //- Its implicit part on the mesh of points event laplacianPoints_
    //  (meshPointsEvent; -1: never reused)
    //  (Dp |Sf|, its face coefficients and diagonal)
    label laplacianPoints_ = -1;
    autoPtr<surfaceScalarField> gammaMagSf_;
    scalarField laplacianUpper_;
    scalarField laplacianDiag_;

    //- fvc::grad(p) of p's event gradPField_ on the points' event
    //  gradPPoints_
    mutable autoPtr<volVectorField> gradP_;
    mutable label gradPField_ = -1;
    mutable label gradPPoints_ = -1;

    //- solveMatrix's work arrays (kept: no allocation per solve)
    scalarField saveDiag_;
    scalarField totalSource_;

    //- PCG with DIC on kept work arrays (pcgDIC) where it applies;
    //  false: OpenFOAM's lduMatrix::solver::New (the tests compare)
    bool ownPcg_ = true;
    bool usedOwnPcg_ = false;  // by the last solve
    pcgDIC pcg_;

    //- The scheme of laplacian(Dp,p) in system/fvSchemes
    laplacianKind laplacianScheme() const;

    //- The Laplacian of a corrected or uncorrected scheme
    tmp<fvScalarMatrix> assembledLaplacian();

    //- pEqn.solve(), the segregated path of fvMatrix<scalar>::solveSegregated
    //  bit for bit, without the mesh's solver-performance record (a
    //  dictionary entry printed and parsed at every solve, read by nothing
    //  here) and its profiling label
    solverPerformance solveMatrix(fvScalarMatrix& pEqn);

    //- Stop (naming the cell) unless 0 < n <= 1 everywhere
    void checkPorosity() const;

    //- Stop (naming the file, cell or face) unless every value of f is
    //  finite and at most maxValue in magnitude
    static void checkMagnitude(const volScalarField& f, scalar maxValue);

    //- Stop (naming the file) unless the field has the given dimensions
    static void checkDimensions(const volScalarField& f, const dimensionSet& dims);

public:

    //- Read constant/transportProperties and the fields of the current time
    explicit darcyPressure(const fvMesh& mesh);

    darcyPressure(const darcyPressure&) = delete;
    darcyPressure& operator=(const darcyPressure&) = delete;

    //- Excess pore pressure [Pa]
    volScalarField& p() { return p_; }
    const volScalarField& p() const { return p_; }

    //- Porosity n of each cell [-]
    volScalarField& porosity() { return porosity_; }
    const volScalarField& porosity() const { return porosity_; }

    //- Volumetric strain rate of the skeleton, positive in expansion [1/s]
    volScalarField& epsilonDot() { return epsilonDot_; }
    const volScalarField& epsilonDot() const { return epsilonDot_; }

    //- Kf [Pa]
    scalar fluidBulkModulus() const { return water_.fluidBulkModulus; }

    //- k [m/s]
    scalar permeability() const { return water_.permeability; }

    //- k/(rhoW g) [m2/(Pa s)]
    scalar conductivity() const { return Dp_.value(); }

    //- Consolidation coefficient of a rigid skeleton, c_v = k Kf/(rhoW g n)
    //  [m2/s], for porosity n
    scalar consolidationCoefficient(scalar n) const
    {
        return conductivity()*water_.fluidBulkModulus/n;
    }

    //- fvc::grad(p) of the current p and mesh (kept until either changes:
    //  the forces' gradient is the next solve's)
    const volVectorField& gradP() const;

    //- fvm::laplacian(Dp, p)'s matrix, bit for bit, as solve() takes it:
    //  for `Gauss <interpolation> corrected | uncorrected` the implicit part
    //  kept per mesh and the correction from gradP(); any other scheme
    //  fvm::laplacian itself (Test-particleMeshMap compares the two)
    tmp<fvScalarMatrix> laplacianMatrix();

    //- Advance p over deltaT (> 0) with the current porosity and
    //  epsilonDot; returns the linear solver's performance
    solverPerformance solve(scalar deltaT);

    //- true (default): PCG with DIC on kept work arrays (pcgDIC, the same
    //  bits); false: through lduMatrix::solver::New (for the tests)
    void setOwnPcg(bool own) { ownPcg_ = own; }

    //- Whether the last solve ran pcgDIC
    bool usedOwnPcg() const { return usedOwnPcg_; }
};


} // End namespace poroDem
} // End namespace Foam

#endif
