// Particles: settings, source, mesh coupling, drag law (constant/pcddProperties).
IOdictionary pcddProperties
(
    IOobject
    (
        "pcddProperties", runTime.constant(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE
    )
);

// Every top-level entry is one pcddFoam reads (a misspelt optional one would fall back to
// its default in silence); the models' <name>Coeffs sub-dictionaries may all be present.
pcddFoam::checkKnownEntries
(
    pcddProperties,
    wordList
    ({
        "particleSource", "slabThickness", "samplesPerDiameter", "alphaMin",
        "momentumInterpolation", "couplingScheme", "dragModel", "logInterval", "maxCourant"
    }),
    wordList({"Coeffs"})
);

const scalar alphaMin = pcddProperties.lookupOrDefault<scalar>("alphaMin", 0.2);
if (!(alphaMin > 0 && alphaMin < 1))
{
    FatalIOErrorInFunction(pcddProperties)
        << "entry 'alphaMin' in " << pcddProperties.name()
        << " must be in (0, 1), got " << alphaMin << exit(FatalIOError);
}

// Face interpolation of the momentum coefficients (see UEqn.H):
//   seriesResistance (default): exact at drag jumps (bed edges);
//   linear: pimpleFoam's, identical to it when there are no particles.
bool seriesResistance = true;
{
    const word mi =
        pcddProperties.lookupOrDefault<word>("momentumInterpolation", "seriesResistance");
    if (mi == "linear")
    {
        seriesResistance = false;
    }
    else if (mi != "seriesResistance")
    {
        FatalIOErrorInFunction(pcddProperties)
            << "entry 'momentumInterpolation' in " << pcddProperties.name()
            << " is '" << mi << "'; valid: seriesResistance linear"
            << exit(FatalIOError);
    }
    Info<< "pcddFoam: momentum interpolation " << mi << endl;
}

// The log's interval: read with the other entries, before anything is written.
#include "createLogControl.H"

// How the gas and the coupled DEM share a coupling interval (pcdd/coupling/coupling_scheme.hpp):
//   sequential (default): the gas solves step k, then the DEM integrates interval k on it;
//   concurrent: the gas sends its fields of t_k at the particles of t_k first, then solves
//   step k while the DEM integrates interval k on them (one interval behind the gas).
// The DEM side learns it at the handshake; the particle source refuses a scheme it cannot run
// (only a DEM in another program, type socket, can run at the same time as the gas).
const word couplingScheme =
    pcddProperties.lookupOrDefault<word>("couplingScheme", "sequential");
if (couplingScheme != "sequential" && couplingScheme != "concurrent")
{
    FatalIOErrorInFunction(pcddProperties)
        << "entry 'couplingScheme' in " << pcddProperties.name() << " is '" << couplingScheme
        << "'; valid: sequential concurrent" << exit(FatalIOError);
}
const bool concurrentScheme = couplingScheme == "concurrent";

// Concurrent scheme: the gas at the particles of the step just solved, interpolated at its end
// (reportParticles.H); the next step sends it to the DEM before it maps its new particle
// state (updateParticles.H) when it holds every particle of it (gasAtLastParticles.H).
pcddFoam::gasAtLastParticles lastGas;
label concurrentSteps = 0, concurrentReused = 0;

pcddFoam::particleMeshCoupling coupling(mesh, pcddProperties);
pcddFoam::dragModel drag(pcddProperties);

// The particles: the type particleSource names (particleSources/particleSourceModel.H), its
// entries read and checked; started after the start-up checks of a coupled run.
autoPtr<pcddFoam::particleSourceModel> particleSources = pcddFoam::particleSourceModel::New
(
    mesh, pcddProperties,
    {drag.name(), drag.kernelPorosity(), couplingScheme, coupling.quasi2D() ? 2 : 3}
);
Info<< "pcddFoam: coupling scheme " << couplingScheme << endl;
if (particleSources->coupledDem())
{
    #include "courantCheck.H"
}
particleSources->start();
pcdd::foam::ParticleSource* const particleSource = particleSources->source();
if (const auto* distributed = particleSources->distribution())
{
    coupling.setDistributed(distributed);
}

// Kernel porosity computed on the gas side (only for sources without one).
std::unique_ptr<pcddFoam::kernelPorosity> kernelEstimator;
std::vector<double> kernelEps;
std::size_t kernelRevision = std::size_t(-1);

autoPtr<volScalarField> alpha2D;
if (coupling.quasi2D())
{
    alpha2D.reset
    (
        new volScalarField
        (
            IOobject
            (
                "alpha2D", runTime.timeName(), mesh,
                IOobject::NO_READ, IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar("one", dimless, 1.0),
            zeroGradientFvPatchScalarField::typeName
        )
    );
}

if (particleSource)
{
    Info<< "pcddFoam: particle source: " << particleSource->describe().c_str()
        << nl << "pcddFoam: " << (coupling.quasi2D() ? "quasi-2D" : "3D")
        << " overlaps";
    if (coupling.quasi2D())
    {
        Info<< ", slab thickness " << coupling.slabThickness() << " m";
    }
    Info<< endl;
}

// ∇p at the cells as the gas momentum equation sees it: with seriesResistance, the Gauss
// gradient of the face pressures (hydrostatic next to walls too). Sent to the particles at the
// end of a step (sequential scheme) or at the start of the next (concurrent: the same fields).
const auto gasPressureGradient = [&]()
{
    return seriesResistance
      ? volVectorField(rhoGas*fvc::surfaceIntegrate(mesh.Sf()*pFace))
      : volVectorField(rhoGas*fvc::grad(p));
};

// The particles at the start: porosity before the first step. Called here for sources the
// solver asks; the in-process DEM gives its first particles only with its first coupling
// step, so there it is called then (before that step, the same order of operations).
const auto initialParticles = [&]()
{
    const pcdd::foam::ParticleSet& set0 =
        pcddFoam::sourceParticles(*particleSource, runTime);
    coupling.update(set0);
    if (drag.kernelPorosity() && set0.kernel_porosity.size() != set0.size())
    {
        // The source brings no kernel porosity: compute it here (core estimator).
        kernelEstimator.reset
        (
            new pcddFoam::kernelPorosity
            (
                mesh, drag.coeffs(), coupling.quasi2D(), coupling.slabThickness()
            )
        );
    }
    coupling.porosity(alpha, alpha2D.get(), alphaMin);
    // A fixed bed starts from its own porosity: no spurious ∂ε/∂t at step 1.
    alpha.oldTime() = alpha;
    if (alphaResumed.valid()) { alpha = alphaResumed(); alpha.oldTime() = alpha; }  // resume: createFields.H
    alphaf = fvc::interpolate(alpha);
    alphaPhi = alphaf*phi;
};
if (particleSource && !particleSources->drivesTimeLoop())
{
    initialParticles();
}

// Deferred correction of the momentum exchange with a moving-particle source (a
// coupled DEM): per cell, what the implicit drag of step k removed from the gas minus
// the drag impulse the particles actually received in step k [N s], returned to the
// gas as an explicit source in step k+1 (README "Momentum conservation").
vectorField& dragDeficit = dragDeficitField.primitiveFieldRef();   // of the last step: pending (written, createFields.H)
vectorField dragDeficitApplied(mesh.nCells(), Zero);   // returned in this step
vector cumulativeGasLoss(Zero);
// Of the step under way, from reportParticles.H to exchangeParticles.H: the drag on each
// particle with the final gas velocity [N], what the momentum equation removed from the gas
// [N s] and the correction it got back [N s].
List<vector> stepDrag;
vector stepGasLoss(Zero);
vector stepCorrectionReturned(Zero);
vector cumulativeParticleImpulse(Zero);
autoPtr<OFstream> momentumFile;
// A resumed run (start time > 0) continues the record files of the run it resumes: their lines
// before its start are kept and the cumulative momentum columns go on from the last kept line
// (resumed_record.hpp); a fresh run starts them anew.
const scalar recordKeepBelow = runTime.value() + 0.5*runTime.deltaTValue();
const bool recordResume = runTime.value() > 0;
if (particleSource && particleSource->impulse_received() && Pstream::master())
{
    mkDir(runTime.globalPath()/"postProcessing"/"pcddFoam");
    const fileName path =
        runTime.globalPath()/"postProcessing"/"pcddFoam"/"momentumExchange.dat";
    const ::pcdd::foam::ResumedRecord earlier = recordResume
        ? ::pcdd::foam::read_resumed_record(path, recordKeepBelow)
        : ::pcdd::foam::ResumedRecord();
    momentumFile.reset(new OFstream(path));
    momentumFile().precision(17);
    if (earlier.lines.empty())
    {
        momentumFile()
            << "# Momentum exchange per gas step [N s], x y z each:" << nl
            << "# time  gasLoss  particleImpulse  correctionReturned"
            << "  cumulativeGasLoss  cumulativeParticleImpulse"
            << "  cumulativeDifference  pendingCorrection" << nl
            << "# gasLoss = what the momentum equation's drag terms removed from the gas"
            << " (implicit drag minus the returned correction); cumulativeDifference ="
            << " pendingCorrection to round-off" << nl;
    }
    for (const std::string& line : earlier.lines)
    {
        momentumFile().stdStream() << line << '\n';
    }
    // Columns: time, then 7 vectors (gasLoss, particleImpulse, correctionReturned,
    // cumulativeGasLoss, cumulativeParticleImpulse, cumulativeDifference, pending).
    const std::vector<double>& last = earlier.last_row;
    if (last.size() == 22)
    {
        cumulativeGasLoss = vector(last[10], last[11], last[12]);
        cumulativeParticleImpulse = vector(last[13], last[14], last[15]);
    }
    else if (recordResume)
    {
        Info<< "pcddFoam: no momentum records before t = " << runTime.value() << " in "
            << path << ": its cumulative columns count from this run's start" << endl;
    }
}

// Conservation record (master only): drag and solid volume sums per step.
// Opened last, once all input has been accepted.
autoPtr<OFstream> conservationFile;
if (Pstream::master())
{
    mkDir(runTime.globalPath()/"postProcessing"/"pcddFoam");
    const fileName path = runTime.globalPath()/"postProcessing"/"pcddFoam"/"conservation.dat";
    const ::pcdd::foam::ResumedRecord earlier = recordResume
        ? ::pcdd::foam::read_resumed_record(path, recordKeepBelow)
        : ::pcdd::foam::ResumedRecord();
    conservationFile.reset(new OFstream(path));
    conservationFile().precision(17);
    if (earlier.lines.empty())
    {
        conservationFile()
            << "# time  sumF_particles(x y z) [N]  sumF_momentumEqn(x y z) [N]"
            << "  sumF_deposited(x y z) [N]  solidVolume_particles [m^3]"
            << "  solidVolume_porosityField [m^3]  clampedCells" << nl;
    }
    for (const std::string& line : earlier.lines)
    {
        conservationFile().stdStream() << line << '\n';
    }
}

