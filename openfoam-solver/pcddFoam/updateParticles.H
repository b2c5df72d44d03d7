// Map the particles of this step onto the mesh: porosity and drag coefficients.
// gasAtParticles holds per-particle results (global, identical on all ranks).
// The per-particle buffers of this file and of reportParticles.H/exchangeParticles.H are
// static: kept from step to step, so a step reuses their storage instead of allocating (and
// having the kernel zero-fill) new memory of nParticles entries each; every entry is written
// before it is read in each step.
static pcdd::foam::GasAtParticles gasAtParticles;
pcddFoam::particleMeshCoupling::porosityStats porosityStats;
if (particleSource)
{
    const pcdd::foam::ParticleSet& set =
        pcddFoam::sourceParticles(*particleSource, runTime);
    // Concurrent scheme, no particle new since the last step: the DEM is sent the gas at the
    // particles of the last step (lastGas, gasAtLastParticles.H) before the new state is mapped,
    // so that it waits only for β_i, not for the overlaps (the gas maps while the DEM
    // integrates). Otherwise the new state is mapped first, as the sequential scheme does.
    const bool reuse = concurrentScheme && lastGas.matches(set);
    const auto mapParticles = [&]()
    {
        addProfiling(particlesMap, "pcddFoam::particles::map");
        coupling.update(set);
        porosityStats = coupling.porosity(alpha, alpha2D.get(), alphaMin);
        alphaf = fvc::interpolate(alpha);
        alphaPhi = alphaf*phi;
        if (porosityStats.clampedCells)
        {
            Info<< "pcddFoam: porosity clamped to alphaMin " << alphaMin
                << " in " << porosityStats.clampedCells << " cells" << endl;
        }
        if (porosityStats.particlesOutside)
        {
            WarningInFunction
                << porosityStats.particlesOutside
                << " particles overlap no cell of the mesh: their drag is lost"
                << endl;
        }
    };
    if (concurrentScheme)
    {
        ++concurrentSteps;
        if (reuse) ++concurrentReused;
    }
    if (!reuse)
    {
        if (exchangePending) exchangeStep();  // the last step's, with its weights
        mapParticles();
    }

    const label n = label(set.size());
    const std::vector<double>* epsKernel = &set.kernel_porosity;
    if (drag.kernelPorosity() && set.kernel_porosity.size() != std::size_t(n))
    {
        if (!kernelEstimator)
        {
            FatalErrorInFunction
                << "particle source " << particleSource->describe().c_str()
                << " stopped providing kernel porosities" << exit(FatalError);
        }
        if (set.revision != kernelRevision)
        {
            kernelEstimator->compute(set, kernelEps);
            kernelRevision = set.revision;
        }
        epsKernel = &kernelEps;
    }

    // u, ν and (a drag law fed the cell porosity) ε at the particles, one reduction.
    static List<vector> Ui;
    static List<scalar> epsCell, nuI;
    if (!reuse)
    {
        addProfiling(particlesGas, "pcddFoam::particles::gasAtParticles");
        const tmp<volScalarField> tnu(laminarTransport.nu());
        if (drag.kernelPorosity())
        {
            coupling.average(U, Ui, tnu(), nuI);
        }
        else
        {
            coupling.average(U, Ui, alpha, epsCell, tnu(), nuI);
        }
    }

    const List<vector>& uAt = reuse ? lastGas.U() : Ui;
    const List<scalar>& nuAt = reuse ? lastGas.nu() : nuI;
    const List<scalar>& epsCellAt = reuse ? lastGas.epsCell() : epsCell;
    addProfiling(particlesDrag, "pcddFoam::particles::drag");
    gasAtParticles.gas_velocity.resize(n);
    gasAtParticles.porosity.resize(n);
    gasAtParticles.beta.resize(n);
    // The drag law's inputs of every particle, then β of all in one call (the law's
    // vectorised form where it has one: PCDD). A particle outside the mesh (warned above) gets
    // no gas and no drag (the gas could not receive its reaction); its cell porosity and ν
    // would be 0, which no drag law accepts: it is given harmless inputs and β = 0 after.
    // ε and β are written where the DEM's data and reportParticles.H read them
    // (gasAtParticles): no copies.
    std::vector<double>& epsIn = gasAtParticles.porosity;
    std::vector<double>& betaI = gasAtParticles.beta;
    static std::vector<double> slipIn, rhoIn, muIn;
    slipIn.resize(n);
    if (rhoIn.size() != std::size_t(n) || (n > 0 && rhoIn[0] != rhoGas.value()))
    {
        rhoIn.assign(n, rhoGas.value());
    }
    muIn.resize(n);
    bool anyOutside = false;
    for (label i = 0; i < n; ++i)
    {
        const bool inside = reuse ? lastGas.overlapsMesh(i) : coupling.overlapsMesh(i);
        anyOutside = anyOutside || !inside;
        const vector v(set.velocity[i][0], set.velocity[i][1], set.velocity[i][2]);
        epsIn[i] = !inside ? 1.0 : drag.kernelPorosity() ? (*epsKernel)[i] : epsCellAt[i];
        slipIn[i] = inside ? mag(uAt[i] - v) : 0.0;
        muIn[i] = inside ? rhoGas.value()*nuAt[i] : 1.0;  // outside: no ν there (0)
    }
    drag.betaMany
    (
        {std::size_t(n), epsIn.data(), slipIn.data(), set.diameter.data(), rhoIn.data(),
         muIn.data()},
        betaI.data()
    );
    for (label i = 0; anyOutside && i < n; ++i)
    {
        const bool inside = reuse ? lastGas.overlapsMesh(i) : coupling.overlapsMesh(i);
        if (!inside) betaI[i] = 0;
    }
    endProfiling(particlesDrag);

    if (concurrentScheme)
    {
        // As soon as β_i is known: the matrix coefficients below are not needed by the DEM.
        #include "sendGasConcurrent.H"
    }
    if (reuse)
    {
        // The DEM has its data: the last step's deficit (its weights are still the
        // coupling's), then this step's particles.
        if (exchangePending) exchangeStep();
        mapParticles();
    }

    // Kd = Σ_i w_ic β_i / (ρ V'_c), KdUp = Σ_i w_ic β_i v_i / (ρ V'_c), with this step's
    // overlap weights (a particle that overlaps no cell now deposits nothing: warned above).
    addProfiling(particlesDeposit, "pcddFoam::particles::depositDrag");
    scalarField& kd = Kd.primitiveFieldRef();
    vectorField& kdUp = KdUp.primitiveFieldRef();
    kd = 0;
    kdUp = Zero;
    for (label i = 0; i < n; ++i)
    {
        if (coupling.overlapsMesh(i))
        {
            const vector v(set.velocity[i][0], set.velocity[i][1], set.velocity[i][2]);
            coupling.depositParticle(i, betaI[i], kd, betaI[i]*v, kdUp);
        }
    }

    const scalarField rhoV(rhoGas.value()*coupling.couplingVolume());
    kd /= rhoV;
    kdUp /= rhoV;
    // Deferred correction (moving-particle sources): the last step's deficit, what the
    // implicit drag removed minus what the particles received [N s per cell], is given
    // back to the gas now as an explicit force per unit mass.
    dragDeficitApplied = dragDeficit;
    kdUp += dragDeficitApplied/(rhoV*runTime.deltaTValue());
    Kd.correctBoundaryConditions();
    KdUp.correctBoundaryConditions();
}
