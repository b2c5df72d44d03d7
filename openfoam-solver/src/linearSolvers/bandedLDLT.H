/*---------------------------------------------------------------------------*\
Class
    Foam::bandedLDLT

Description
    A direct solver for symmetric lduMatrices: the banded LDL^T factorisation of the whole
    matrix, then the two triangular solves (exact to round-off, one "iteration"). Selected in
    fvSolution like OpenFOAM's own solvers:

        p { solver bandedLDLT; tolerance 1e-6; relTol 0; }

    For the small, narrow meshes of the project's cases (the micro riser: 1600 cells of a
    10 x 160 block, bandwidth 10) it costs O(n b^2) per solve, far less than the ~65 PCG
    iterations the pressure needs there (bench/coupled/README.md). Its limits, each an error
    that says what to do:
      - the whole matrix on one process: no coupled patches (processor, cyclic); decomposed
        cases use PCG;
      - a bandwidth b (max |upper - lower| cell label of a face) with n (b + 1) doubles of
        storage up to 1e8 (renumberMesh narrows the band of a general mesh);
      - a non-singular matrix (a zero pivot names the field: e.g. p without a reference).
    The residuals it reports are OpenFOAM's normalised ones (as PCG's), before and after.

SourceFiles
    bandedLDLT.C
\*---------------------------------------------------------------------------*/

#ifndef pcddBandedLDLT_H
#define pcddBandedLDLT_H

#include "lduMatrix.H"

namespace Foam
{

class bandedLDLT
:
    public lduMatrix::solver
{
public:

    TypeName("bandedLDLT");

    bandedLDLT
    (
        const word& fieldName,
        const lduMatrix& matrix,
        const FieldField<Field, scalar>& interfaceBouCoeffs,
        const FieldField<Field, scalar>& interfaceIntCoeffs,
        const lduInterfaceFieldPtrsList& interfaces,
        const dictionary& solverControls
    );

    virtual ~bandedLDLT() = default;

    virtual solverPerformance solve
    (
        scalarField& psi,
        const scalarField& source,
        const direction cmpt = 0
    ) const;
};

} // End namespace Foam

#endif
