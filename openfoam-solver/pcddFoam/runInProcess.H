// The run with the DEM in this process: LIGGGHTS reads its input; its fix coupling/pcdd
// (transport inprocess) calls the in-process source at each coupling step, which runs
// gasStep() (advance) and finishStep() (exchanged). The gas and the DEM must cover the same
// time: a DEM asking for a step past endTime stops with an error (in the DEM's ERROR, naming
// the coupling step and endTime); a DEM input that ends before endTime is an error here.
{
    // The solver's floating-point traps on in its own steps, off in LIGGGHTS (fp_traps.hpp).
    const int solverTraps = pcdd::foam::FpTraps::current();
    inProcess->set_steps
    ({
        [&]()
        {
            pcdd::foam::FpTraps on(solverTraps);
            return runTime.run();
        },
        [&]()
        {
            OStringStream os;
            os  << "endTime " << runTime.endTime().value() << " s, deltaT "
                << runTime.deltaTValue() << " s";
            return std::string(os.str());
        },
        [&]()
        {
            pcdd::foam::FpTraps on(solverTraps);
            initialParticles();
        },
        [&]()
        {
            pcdd::foam::FpTraps on(solverTraps);
            gasStep();
        },
        [&]()
        {
            pcdd::foam::FpTraps on(solverTraps);
            finishStep();
        }
    });
    try
    {
        pcdd::foam::FpTraps off(0);
        inProcessDem->run(MPI_COMM_WORLD, demRun, *inProcess);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "the in-process DEM (" << demRun.input.c_str() << "): " << e.what()
            << exit(FatalError);
    }
    const label done = label(inProcess->coupling_steps());
    if (inProcess->aborted())
    {
        FatalErrorInFunction
            << "the in-process DEM (" << demRun.input.c_str() << ") stopped with an error: "
            << inProcess->abort_reason().c_str() << exit(FatalError);
    }
    if (!inProcess->handshaken())
    {
        FatalErrorInFunction
            << "the DEM input " << demRun.input.c_str() << " (log " << demRun.log.c_str()
            << ") ended without coupling: it needs a fix coupling/pcdd with transport"
            << " inprocess and a run" << exit(FatalError);
    }
    if (inProcess->mid_step())
    {
        FatalErrorInFunction
            << "the DEM input " << demRun.input.c_str() << " ended in the middle of coupling"
            << " step " << done + 1 << " (its run is not a whole number of gas steps)"
            << exit(FatalError);
    }
    if (runTime.run())
    {
        FatalErrorInFunction
            << "the DEM input " << demRun.input.c_str() << " ended after " << done
            << " coupling steps (t = " << runTime.value() << " s), but the gas solver's"
            << " endTime " << runTime.endTime().value() << " s (deltaT "
            << runTime.deltaTValue() << " s) needs more: make both cover the same time"
            << exit(FatalError);
    }
    Info<< "pcddFoam: the in-process DEM ran " << done << " coupling steps of "
        << inProcess->dem_steps_per_coupling() << " DEM steps" << endl;
}
