// The rest of a gas step, once the particles' impulses over it are known (after
// reportParticles.H; with the in-process DEM, called when its n DEM steps are done): what the
// particles actually received (a coupled DEM), the deficit F_i Δt − I_i, deposited with this
// step's weights, is returned to the gas in the next step; the momentum record. Run by
// pcddFoam.C's exchangeStep for the step of time exchangeTime (its log flag exchangeLogged): at
// the step's end, or (concurrent scheme) deferred into the next step until it has sent the DEM
// its gas data, from the impulses copied at the step's end (exchangeImpulses).
if (particleSource)
{
    addProfiling(particlesDeficit, "pcddFoam::particles::deficit");
    const label n = coupling.nParticles();
    const List<vector>& Fi = stepDrag;
    const vector& gasLoss = stepGasLoss;
    const vector& correctionReturned = stepCorrectionReturned;
    const std::vector<pcdd::foam::Vec3>* received =
        exchangeImpulses ? exchangeImpulses : particleSource->impulse_received();
    if (received)
    {
        if (received->size() != std::size_t(n))
        {
            FatalErrorInFunction
                << "particle source " << particleSource->describe().c_str()
                << " reported impulses for " << label(received->size())
                << " particles, the step had " << n << exit(FatalError);
        }
        // Σ_i I_i, each particle once (distributed copies: the primary one), and the cell
        // deposit of the deficit (deposit()'s numbers), in this loop.
        dragDeficit = Zero;
        vector particleImpulse(Zero);
        for (label i = 0; i < n; ++i)
        {
            const vector Ii((*received)[i][0], (*received)[i][1], (*received)[i][2]);
            const vector deficit(Fi[i]*runTime.deltaTValue() - Ii);
            if (coupling.counted(i)) particleImpulse += Ii;
            coupling.depositParticle(i, deficit, dragDeficit);
        }
        coupling.reduceParticleSum(particleImpulse);
        const vector pending = gSum(dragDeficit);
        cumulativeGasLoss += gasLoss;
        cumulativeParticleImpulse += particleImpulse;
        const vector difference = cumulativeGasLoss - cumulativeParticleImpulse;
        if (exchangeLogged)
        Info<< "pcddFoam: momentum exchange: gas lost " << gasLoss
            << " N s, particles received " << particleImpulse
            << " N s; cumulative difference " << difference
            << " N s, pending correction " << pending << " N s" << endl;
        if (momentumFile)
        {
            OFstream& os = momentumFile();
            os  << exchangeTime;
            for (const vector& v :
                {gasLoss, particleImpulse, correctionReturned, cumulativeGasLoss,
                 cumulativeParticleImpulse, difference, pending})
            {
                os  << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
            }
            os  << endl;
        }
    }
}
