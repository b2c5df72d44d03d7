// Continuity errors of the volume-averaged gas: ∂ε/∂t + ∇·(ε u).
{
    volScalarField contErr(fvc::ddt(alpha) + fvc::div(alphaPhi));

    const scalar sumLocalContErr = runTime.deltaTValue()*
        mag(contErr)().weightedAverage(mesh.V()).value();

    const scalar globalContErr = runTime.deltaTValue()*
        contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    if (logStep)
    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
