#include "bandedLDLT.H"

#include <algorithm>
#include <cmath>
#include <vector>

#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(bandedLDLT, 0);

    lduMatrix::solver::addsymMatrixConstructorToTable<bandedLDLT>
        addbandedLDLTSymMatrixConstructorToTable_;
}

Foam::bandedLDLT::bandedLDLT
(
    const word& fieldName,
    const lduMatrix& matrix,
    const FieldField<Field, scalar>& interfaceBouCoeffs,
    const FieldField<Field, scalar>& interfaceIntCoeffs,
    const lduInterfaceFieldPtrsList& interfaces,
    const dictionary& solverControls
)
:
    lduMatrix::solver
    (
        fieldName,
        matrix,
        interfaceBouCoeffs,
        interfaceIntCoeffs,
        interfaces,
        solverControls
    )
{}

Foam::solverPerformance Foam::bandedLDLT::solve
(
    scalarField& psi,
    const scalarField& source,
    const direction cmpt
) const
{
    solverPerformance perf(typeName, fieldName_);

    forAll(interfaces_, patchi)
    {
        if (interfaces_.set(patchi))
        {
            FatalErrorInFunction
                << "solver bandedLDLT for " << fieldName_ << " factorises the whole matrix on"
                << " one process: this mesh has coupled patches (processor or cyclic; patch "
                << patchi << "). Use PCG (e.g. { solver PCG; preconditioner DIC; }) for a"
                << " decomposed or cyclic case" << exit(FatalError);
        }
    }

    const label n = psi.size();
    const labelUList& lower = matrix_.lduAddr().lowerAddr();
    const labelUList& upper = matrix_.lduAddr().upperAddr();
    const scalarField& diag = matrix_.diag();
    const scalarField& offDiag = matrix_.upper();   // symmetric: lower() is the same

    // The initial residual, normalised as OpenFOAM's iterative solvers do.
    scalarField wA(n);
    matrix_.Amul(wA, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    scalarField rA(source - wA);
    scalarField tmpField(n);
    const scalar normFactor = this->normFactor(psi, source, wA, tmpField);
    perf.initialResidual() = gSumMag(rA, matrix().mesh().comm())/normFactor;
    perf.finalResidual() = perf.initialResidual();
    if (n == 0 || maxIter_ == 0)
    {
        return perf;
    }

    label b = 0;
    forAll(lower, facei)
    {
        b = max(b, upper[facei] - lower[facei]);
    }
    const label w = b + 1;   // row length of the band: A(i, i - k), k = 0..b
    if (scalar(n)*scalar(w) > 1e8)
    {
        FatalErrorInFunction
            << "solver bandedLDLT for " << fieldName_ << ": " << n << " cells with a bandwidth"
            << " of " << b << " need " << scalar(n)*scalar(w)*8/1e9 << " GB of band; narrow"
            << " it with renumberMesh or use PCG" << exit(FatalError);
    }

    // band[i w + k] = A(i, i - k); after the factorisation L(i, i - k) (k >= 1) and D(i) (k 0).
    std::vector<double> band(std::size_t(n)*w, 0.0);
    for (label i = 0; i < n; ++i)
    {
        band[std::size_t(i)*w] = diag[i];
    }
    forAll(lower, facei)
    {
        const label l = lower[facei], u = upper[facei];
        band[std::size_t(u)*w + (u - l)] = offDiag[facei];
    }

    // LDL^T, row by row: L(i, j) = (A(i, j) - sum_k L(i, k) D(k) L(j, k)) / D(j), D(i) = A(i, i)
    // - sum_k L(i, k)^2 D(k), with k over the band of both rows. No pivoting: the pressure
    // matrix is definite (of one sign) once it has a reference value or a fixed-value patch.
    std::vector<double> ld(w, 0.0);   // L(i, k) D(k) of the current row, by k - (i - b)
    for (label i = 0; i < n; ++i)
    {
        double* row = &band[std::size_t(i)*w];
        const label j0 = max(label(0), i - b);
        for (label j = j0; j < i; ++j)
        {
            const double* rowj = &band[std::size_t(j)*w];
            const label k0 = max(j0, j - b);
            double s = row[i - j];
            for (label k = k0; k < j; ++k)
            {
                s -= ld[k - (i - b)]*rowj[j - k];
            }
            const double lij = s/rowj[0];
            row[i - j] = lij;
            ld[j - (i - b)] = lij*rowj[0];
        }
        double d = row[0];
        for (label j = j0; j < i; ++j)
        {
            d -= ld[j - (i - b)]*row[i - j];
        }
        if (!(std::abs(d) > 0) || !std::isfinite(d))
        {
            FatalErrorInFunction
                << "solver bandedLDLT for " << fieldName_ << ": pivot " << d << " at cell "
                << i << ": the matrix is singular (e.g. a pressure without a reference value"
                << " or fixed-value patch) or not definite" << exit(FatalError);
        }
        row[0] = d;
    }

    // L y = s, D z = y, L^T x = z.
    std::vector<double> x(source.begin(), source.end());
    for (label i = 0; i < n; ++i)
    {
        const double* row = &band[std::size_t(i)*w];
        double s = x[i];
        for (label j = max(label(0), i - b); j < i; ++j)
        {
            s -= row[i - j]*x[j];
        }
        x[i] = s;
    }
    for (label i = 0; i < n; ++i)
    {
        x[i] /= band[std::size_t(i)*w];
    }
    for (label i = n - 1; i >= 0; --i)
    {
        double s = x[i];
        for (label j = i + 1; j <= min(n - 1, i + b); ++j)
        {
            s -= band[std::size_t(j)*w + (j - i)]*x[j];
        }
        x[i] = s;
    }
    forAll(psi, i)
    {
        psi[i] = x[i];
    }

    matrix_.Amul(wA, psi, interfaceBouCoeffs_, interfaces_, cmpt);
    rA = source - wA;
    perf.finalResidual() = gSumMag(rA, matrix().mesh().comm())/normFactor;
    perf.nIterations() = 1;
    perf.checkConvergence(tolerance_, relTol_);
    return perf;
}
