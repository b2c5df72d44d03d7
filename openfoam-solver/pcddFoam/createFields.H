#include "readGravitationalAcceleration.H"

Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);

// Gas density: the drag laws need ρ_g and μ_g = ρ_g ν.
dimensionedScalar rhoGas("rho", dimDensity, laminarTransport);
if (!(rhoGas.value() > 0))
{
    FatalIOErrorInFunction(laminarTransport)
        << "entry 'rho' in " << laminarTransport.name() << " must be > 0"
        << exit(FatalIOError);
}

// Resuming a coupled run (doc/restart.md): a time directory written by pcddFoam holds
// dragDeficit (below). Then its alpha, the porosity of the last step before the write, is the
// old-time porosity of the next step (∂ε/∂t), exactly as in a run that had not stopped;
// otherwise alpha comes from the particles at the start (createParticles.H).
const bool resumeRun =
    IOobject
    (
        "dragDeficit", runTime.timeName(), mesh, IOobject::MUST_READ
    ).typeHeaderOk<volVectorField>(true);

if (resumeRun)
{
    // The time of the uninterrupted run (Δt added step by step), not the value parsed from the
    // directory name that OpenFOAM starts from: the steps that follow then have the same times.
    const IOdictionary timeDict
    (
        IOobject
        (
            "time", runTime.timeName(), "uniform", runTime,
            IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
        )
    );
    scalar storedTime = 0;
    if (timeDict.readIfPresent("value", storedTime))
    {
        if (mag(storedTime - runTime.value()) > 1e-6*runTime.deltaTValue())
        {
            FatalIOErrorInFunction(timeDict)
                << "entry 'value' " << storedTime << " in " << timeDict.objectPath()
                << " is not the time " << runTime.timeName() << " of its directory"
                << exit(FatalIOError);
        }
        runTime.setTime(storedTime, runTime.timeIndex());
    }
}

// Gas porosity ε (written as alpha); 1 until the particles are mapped.
volScalarField alpha
(
    IOobject
    (
        "alpha", runTime.timeName(), mesh,
        resumeRun ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
// The porosity of the written time, kept for createParticles.H (which maps the particles
// at the start, then puts this back).
autoPtr<volScalarField> alphaResumed;
if (resumeRun)
{
    if (!alpha.typeHeaderOk<volScalarField>(true))
    {
        FatalErrorInFunction
            << "time " << runTime.timeName() << " holds dragDeficit but no alpha: a coupled"
            << " run resumes from both (written together by pcddFoam); file "
            << alpha.objectPath() << " is missing" << exit(FatalError);
    }
    alphaResumed.reset(new volScalarField("alphaResumed", alpha));
    Info<< "pcddFoam: resuming at time " << runTime.timeName()
        << " with its alpha (old-time porosity), dragDeficit, phi and pFace" << endl;
}
alpha.oldTime();

surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
// Gas volume flux ε_f φ: what continuity conserves (written for the checks).
surfaceScalarField alphaPhi
(
    IOobject("alphaPhi", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    alphaf*phi
);

// Face pressure of the seriesResistance interpolation (halfCellFaces.H). The momentum
// predictor of a step uses the last step's value: written, and read back on a resume.
surfaceScalarField pFace
(
    IOobject("pFace", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    linearInterpolate(p)
);

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>> turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alpha, U, alphaPhi, phi, laminarTransport
    )
);

// Semi-implicit drag: S_p/ρ = Kd u − KdUp per unit volume (kinematic).
volScalarField Kd
(
    IOobject("Kd", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField KdUp
(
    IOobject("KdUp", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimVelocity/dimTime, Zero),
    zeroGradientFvPatchVectorField::typeName
);
// Drag the particles take from the gas, deposited per cell [N].
volVectorField Fdrag
(
    IOobject("Fdrag", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector(dimForce, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Deferred momentum correction [N s per cell]: what the implicit drag of the last step removed
// from the gas minus the impulse the particles received in it, returned to the gas in the next
// step (updateParticles.H, reportParticles.H). Written, and read back on a resume, so that a
// resumed run returns the same correction as one that had not stopped; zero without a coupled
// DEM. Its presence in a time directory marks a resumable time (resumeRun above).
volVectorField dragDeficitField
(
    IOobject
    (
        "dragDeficit", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedVector(dimForce*dimTime, Zero),
    calculatedFvPatchVectorField::typeName
);
