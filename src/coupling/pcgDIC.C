#include "pcgDIC.H"

#include "DICPreconditioner.H"

namespace Foam
{
namespace poroDem
{


bool pcgDIC::applies
(
    const lduMatrix& matrix,
    const lduInterfaceFieldPtrsList& interfaces,
    const dictionary& controls
)
{
    // lduMatrix::solver::New: a diagonal matrix gets the diagonal solver,
    // a symmetric one the symmetric table's `solver`
    if (matrix.diagonal() || !matrix.symmetric()) return false;
    if (controls.get<word>("solver") != "PCG") return false;
    if (lduMatrix::preconditioner::getName(controls) != "DIC") return false;
    forAll(interfaces, patchi)
    {
        if (interfaces.set(patchi)) return false;
    }
    return true;
}


void pcgDIC::precondition(const lduMatrix& matrix)
{
    // DICPreconditioner::precondition(wA, rA)
    scalar* __restrict__ wAPtr = wA_.begin();
    const scalar* __restrict__ rAPtr = rA_.begin();
    const scalar* __restrict__ rDPtr = rD_.begin();

    const label* const __restrict__ uPtr = matrix.lduAddr().upperAddr().begin();
    const label* const __restrict__ lPtr = matrix.lduAddr().lowerAddr().begin();
    const scalar* const __restrict__ upperPtr = matrix.upper().begin();

    const label nCells = wA_.size();
    const label nFaces = matrix.upper().size();
    const label nFacesM1 = nFaces - 1;

    for (label cell=0; cell<nCells; cell++)
    {
        wAPtr[cell] = rDPtr[cell]*rAPtr[cell];
    }
    for (label face=0; face<nFaces; face++)
    {
        wAPtr[uPtr[face]] -= rDPtr[uPtr[face]]*upperPtr[face]*wAPtr[lPtr[face]];
    }
    for (label face=nFacesM1; face>=0; face--)
    {
        wAPtr[lPtr[face]] -= rDPtr[lPtr[face]]*upperPtr[face]*wAPtr[uPtr[face]];
    }
}


solverPerformance pcgDIC::solve
(
    const word& fieldName,
    const lduMatrix& matrix,
    const FieldField<Field, scalar>& interfaceBouCoeffs,
    const lduInterfaceFieldPtrsList& interfaces,
    const dictionary& controls,
    scalarField& psi,
    const scalarField& source
)
{
    // lduMatrix::solver::readControls
    const label maxIter = controls.lookupOrDefault<label>("maxIter", 1000);
    const label minIter = controls.lookupOrDefault<label>("minIter", 0);
    const scalar tolerance = controls.lookupOrDefault<scalar>("tolerance", 1e-6);
    const scalar relTol = controls.lookupOrDefault<scalar>("relTol", 0);
    const direction cmpt = 0;

    // PCG::scalarSolve from here, its fields in the work arrays
    solverPerformance solverPerf("DICPCG", fieldName);

    const label nCells = psi.size();
    pA_.setSize(nCells);
    wA_.setSize(nCells);
    rA_.setSize(nCells);
    scalar* __restrict__ psiPtr = psi.begin();
    scalar* __restrict__ pAPtr = pA_.begin();
    scalar* __restrict__ wAPtr = wA_.begin();
    scalar* __restrict__ rAPtr = rA_.begin();

    scalar wArA = solverPerf.great_;
    scalar wArAold = wArA;

    matrix.Amul(wA_, psi, interfaceBouCoeffs, interfaces, cmpt);

    for (label cell=0; cell<nCells; cell++)
    {
        rAPtr[cell] = source[cell] - wAPtr[cell];
    }

    matrix.setResidualField(rA_, fieldName, false);

    // lduMatrix::solver::normFactor (pA as its tmpField); the sum of the
    // two magnitudes per cell is the field gSum adds up
    matrix.sumA(pA_, interfaceBouCoeffs, interfaces);
    pA_ *= gAverage(psi, matrix.mesh().comm());
    scalar normSum = 0;
    for (label cell=0; cell<nCells; cell++)
    {
        normSum += mag(wAPtr[cell] - pAPtr[cell]) + mag(source[cell] - pAPtr[cell]);
    }
    reduce(normSum, sumOp<scalar>(), Pstream::msgType(), matrix.mesh().comm());
    const scalar normFactor = normSum + solverPerformance::small_;

    solverPerf.initialResidual() = gSumMag(rA_, matrix.mesh().comm())/normFactor;
    solverPerf.finalResidual() = solverPerf.initialResidual();

    if (minIter > 0 || !solverPerf.checkConvergence(tolerance, relTol))
    {
        // DICPreconditioner's constructor
        rD_ = matrix.diag();
        DICPreconditioner::calcReciprocalD(rD_, matrix);

        do
        {
            wArAold = wArA;

            precondition(matrix);

            wArA = gSumProd(wA_, rA_, matrix.mesh().comm());

            if (solverPerf.nIterations() == 0)
            {
                for (label cell=0; cell<nCells; cell++)
                {
                    pAPtr[cell] = wAPtr[cell];
                }
            }
            else
            {
                const scalar beta = wArA/wArAold;
                for (label cell=0; cell<nCells; cell++)
                {
                    pAPtr[cell] = wAPtr[cell] + beta*pAPtr[cell];
                }
            }

            matrix.Amul(wA_, pA_, interfaceBouCoeffs, interfaces, cmpt);

            const scalar wApA = gSumProd(wA_, pA_, matrix.mesh().comm());

            if (solverPerf.checkSingularity(mag(wApA)/normFactor)) break;

            const scalar alpha = wArA/wApA;
            for (label cell=0; cell<nCells; cell++)
            {
                psiPtr[cell] += alpha*pAPtr[cell];
                rAPtr[cell] -= alpha*wAPtr[cell];
            }

            solverPerf.finalResidual() = gSumMag(rA_, matrix.mesh().comm())/normFactor;

        } while
        (
            (
              ++solverPerf.nIterations() < maxIter
            && !solverPerf.checkConvergence(tolerance, relTol)
            )
         || solverPerf.nIterations() < minIter
        );
    }

    matrix.setResidualField(rA_, fieldName, false);

    return solverPerf;
}


} // End namespace poroDem
} // End namespace Foam
