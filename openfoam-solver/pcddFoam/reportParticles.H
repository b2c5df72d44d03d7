// After the step's PIMPLE loop: drag on each particle with the final gas velocity, the cell
// deposit of it, the conservation record, and the gas state for the source. The rest of the
// step, once the particles' impulses are known, is exchangeParticles.H. With the concurrent
// coupling scheme the gas state went to the DEM at the start of the step (sendGasConcurrent.H);
// here only the impulses are awaited.
if (particleSource)
{
    const pcdd::foam::ParticleSet& set =
        pcddFoam::sourceParticles(*particleSource, runTime);
    const label n = coupling.nParticles();
    addProfiling(particlesReport, "pcddFoam::particles::report");
    const volVectorField gradP(gasPressureGradient());
    // u and ∇p at the particles (one reduction for both).
    static List<vector> Ui, gradPi;  // kept across steps (see updateParticles.H)
    coupling.average(U, Ui, gradP, gradPi);

    List<vector>& Fi = stepDrag;
    Fi.setSize(n);
    // Σ_i F_i, each particle once (distributed copies: the primary one), and the cell
    // deposit of F_i (deposit()'s numbers), in this loop.
    vectorField& fd = Fdrag.primitiveFieldRef();
    fd = Zero;
    vector sumParticles(Zero);
    for (label i = 0; i < n; ++i)
    {
        const vector v(set.velocity[i][0], set.velocity[i][1], set.velocity[i][2]);
        Fi[i] = gasAtParticles.beta[i]*(Ui[i] - v);
        if (coupling.counted(i)) sumParticles += Fi[i];
        coupling.depositParticle(i, Fi[i], fd);
    }
    if (!concurrentScheme)
    {
        // The gas the DEM is sent now (sourceReceive below); the concurrent scheme sent it at
        // the step's start (sendGasConcurrent.H).
        gasAtParticles.gas_velocity.resize(n);
        gasAtParticles.grad_p.resize(n);
        for (label i = 0; i < n; ++i)
        {
            for (direction k = 0; k < 3; ++k)
            {
                gasAtParticles.gas_velocity[i][k] = Ui[i][k];
                gasAtParticles.grad_p[i][k] = gradPi[i][k];
            }
        }
    }
    coupling.reduceParticleSum(sumParticles);
    Fdrag.correctBoundaryConditions();

    // The momentum equation's own sink ρ V' (Kd u − KdUp), summed over cells,
    // must equal Σ_i F_i: the implicit drag conserves momentum.
    const vectorField sinkCells
    (
        rhoGas.value()*coupling.couplingVolume()
       *(Kd.primitiveField()*U.primitiveField() - KdUp.primitiveField())
    );
    // The drag part of the sink (the returned deficit of the last step taken out again).
    const vector correctionReturned = gSum(dragDeficitApplied);
    const vector sumNet = gSum(sinkCells);
    const vector gasLoss = sumNet*runTime.deltaTValue();
    stepGasLoss = gasLoss;
    stepCorrectionReturned = correctionReturned;
    const vector sumCells = sumNet + correctionReturned/runTime.deltaTValue();
    const vector sumDeposited = gSum(fd);

    if (logStep)
    Info<< "pcddFoam: drag sum over particles " << sumParticles
        << " N, in the momentum equation " << sumCells
        << " N, deposited " << sumDeposited << " N" << nl
        << "pcddFoam: solid volume of particles "
        << porosityStats.solidVolumeParticles << " m^3, from the porosity field "
        << porosityStats.solidVolumeCells << " m^3" << endl;
    if (conservationFile)
    {
        conservationFile()
            << runTime.value() << ' '
            << sumParticles.x() << ' ' << sumParticles.y() << ' ' << sumParticles.z() << ' '
            << sumCells.x() << ' ' << sumCells.y() << ' ' << sumCells.z() << ' '
            << sumDeposited.x() << ' ' << sumDeposited.y() << ' ' << sumDeposited.z() << ' '
            << porosityStats.solidVolumeParticles << ' '
            << porosityStats.solidVolumeCells << ' '
            << porosityStats.clampedCells << endl;
    }
    if (concurrentScheme)
    {
        // What the next step sends the DEM first if it holds its particles (see
        // updateParticles.H): the gas after this step at these particles. Not across a write
        // time, where a resumed run starts without it.
        if (runTime.writeTime())
        {
            lastGas.clear();
        }
        else
        {
            static List<bool> overlaps;  // kept across steps (see updateParticles.H)
            overlaps.setSize(n);
            for (label i = 0; i < n; ++i)
            {
                overlaps[i] = coupling.overlapsMesh(i);
            }
            List<scalar> nuLast(coupling.average(laminarTransport.nu()()));
            List<scalar> epsLast
            (
                drag.kernelPorosity() ? List<scalar>() : coupling.average(alpha)
            );
            // Ui and gradPi are rewritten whole in the next step (coupling.average): their
            // storage goes to lastGas, lastGas's old storage comes back (no copies).
            lastGas.take(set, Ui, gradPi, nuLast, epsLast, overlaps);
        }
        endProfiling(particlesReport);
        // The DEM has had this step's gas data since its start (sendGasConcurrent.H) and
        // integrated the interval meanwhile: its impulses of the step.
        pcddFoam::sourceAwaitImpulses(*particleSource, runTime);
    }
    else
    {
        endProfiling(particlesReport);
        pcddFoam::sourceReceive(*particleSource, gasAtParticles, runTime);
    }
}
