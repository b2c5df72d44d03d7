// Whether the gas step about to be taken writes its log block (createLogControl.H): the first
// step of the run, every logInterval-th after it, and the last one.
{
    const bool last =
        runTime.value() + 1.5*runTime.deltaTValue() > runTime.endTime().value();
    logStep = logStepsDone % logInterval == 0 || last;
    ++logStepsDone;
    const int solverLog = logStep ? solverLogLevel : 0;
    SolverPerformance<scalar>::debug = solverLog;
    SolverPerformance<vector>::debug = solverLog;
}
