/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::pcgDIC

Description
    OpenFOAM's PCG with the DIC preconditioner (v1912: PCG::scalarSolve,
    DICPreconditioner), the same operations in the same order, on work
    arrays kept between solves (issue 17: no allocation, no run-time
    selection of solver and preconditioner per fluid update). The matrix's
    own Amul and sumA are called; only the preconditioner's sweeps are
    written out here.

    applies() says when it stands in for lduMatrix::solver::New(...)->solve:
    solver PCG, preconditioner DIC, a symmetric matrix that is not diagonal,
    no coupled interface (a processor or cyclic patch goes the general way).
    darcyPressure::solveMatrix uses it then; Test-particleMeshMap check (h)
    compares the two bit for bit.

SourceFiles
    pcgDIC.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_pcgDIC_H
#define poroDem_pcgDIC_H

#include "lduMatrix.H"

namespace Foam
{
namespace poroDem
{

class pcgDIC
{
    //- Work arrays of one solve (sized to the matrix at the first solve)
    scalarField rD_, pA_, wA_, rA_;

    //- DICPreconditioner::precondition with the reciprocal diagonal rD_
    void precondition(const lduMatrix& matrix);

public:

    //- Whether solve() gives what lduMatrix::solver::New with these
    //  controls gives
    static bool applies
    (
        const lduMatrix& matrix,
        const lduInterfaceFieldPtrsList& interfaces,
        const dictionary& controls
    );

    //- PCG with DIC on matrix (applies() true), as
    //  lduMatrix::solver::New(fieldName, ...)->solve(psi, source)
    solverPerformance solve
    (
        const word& fieldName,
        const lduMatrix& matrix,
        const FieldField<Field, scalar>& interfaceBouCoeffs,
        const lduInterfaceFieldPtrsList& interfaces,
        const dictionary& controls,
        scalarField& psi,
        const scalarField& source
    );
};


} // End namespace poroDem
} // End namespace Foam

#endif
