// Concurrent coupling scheme (couplingScheme concurrent; in updateParticles.H as soon as β_i
// is known, before the drag is deposited into the matrix coefficients): the gas of t_k goes to
// the DEM now, before the gas solves step k, so that the DEM integrates interval k while the
// gas solves it. It holds β_i of this step (the same β as the gas matrix gets: the drag stays
// semi-implicit on both sides) and u, ∇p of the fields of t_k (the last step's solution) at
// the particles: those of t_(k-1), interpolated at the end of the last step (lastGas,
// reportParticles.H), when it holds all of them (gasAtLastParticles.H); else those of t_k,
// mapped first.
// The DEM's impulses of the step are awaited at its end (reportParticles.H); the deferred
// correction then accounts their difference to the gas's implicit drag exactly as in the
// sequential scheme.
{
    addProfiling(particlesSendGas, "pcddFoam::particles::sendGas");
    static List<vector> gradPi;  // kept across steps (see above)
    if (!reuse)
    {
        gradPi = coupling.average(gasPressureGradient());
    }
    const List<vector>& gradPAt = reuse ? lastGas.gradP() : gradPi;
    gasAtParticles.grad_p.resize(n);
    for (label i = 0; i < n; ++i)
    {
        for (direction k = 0; k < 3; ++k)
        {
            gasAtParticles.gas_velocity[i][k] = uAt[i][k];
            gasAtParticles.grad_p[i][k] = gradPAt[i][k];
        }
    }
    pcddFoam::sourceSendGas(*particleSource, gasAtParticles, runTime);
}
