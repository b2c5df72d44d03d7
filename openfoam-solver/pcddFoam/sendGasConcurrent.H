// Concurrent coupling scheme (couplingScheme concurrent; in updateParticles.H as soon as β_i
// is known, before the drag is deposited into the matrix coefficients): the gas at the
// particles at the START of step k goes to the DEM now, before the gas solves the step, so
// that the DEM integrates interval k while the gas solves it. It holds β_i of this step
// (the slip u^k − v^k, the same β as the gas matrix gets: the drag stays semi-implicit on both
// sides), u^k at the particles of t_k (Ui above: the fields of t_k, the last step's solution)
// and ∇p of the fields of t_k. The DEM's impulses of the step are awaited at its end
// (reportParticles.H); the deferred correction then accounts their difference to the gas's
// implicit drag exactly as in the sequential scheme.
{
    static List<vector> gradPi;  // kept across steps (see above)
    gradPi = coupling.average(gasPressureGradient());
    gasAtParticles.grad_p.resize(n);
    for (label i = 0; i < n; ++i)
    {
        for (direction k = 0; k < 3; ++k)
        {
            gasAtParticles.gas_velocity[i][k] = Ui[i][k];
            gasAtParticles.grad_p[i][k] = gradPi[i][k];
        }
    }
    pcddFoam::sourceSendGas(*particleSource, gasAtParticles, runTime);
}
