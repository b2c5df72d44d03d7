// particleSource { type inProcess; demInput "in.dem"; demLog "log.liggghts";
//                  demScreen none; demVariables { nsteps 800; } }
// The DEM runs in this process: pcddFoam creates a LIGGGHTS instance on its own ranks (after
// the mesh), and the input's fix coupling/pcdd (transport inprocess) drives the gas steps
// (runInProcess.H). Each particle goes to the ranks whose cells it overlaps.
// Owned by particleSource (the loop's view); this is the in-process interface of it.
pcdd::foam::InProcessParticleSource* inProcess = nullptr;
pcdd::coupling::DemRunSettings demRun;
// The in-process DEM library (in-process/), loaded here so that a missing one is an input error
// before anything runs.
std::unique_ptr<pcdd::foam::InProcessDem> inProcessDem;
bool ownMpi = false;   // MPI_Init called here (a serial run: OpenFOAM did not)
if (inProcessSource)
{
    const dictionary& srcDict = pcddProperties.subDict("particleSource");
    try
    {
        inProcessDem.reset
        (
            new pcdd::foam::InProcessDem(pcdd::foam::in_process_dem_library())
        );
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(srcDict)
            << "entry 'type' in " << srcDict.name() << " is 'inProcess': " << e.what()
            << exit(FatalIOError);
    }
    if (runTime.controlDict().lookupOrDefault<Switch>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "entry 'adjustTimeStep' in " << runTime.controlDict().name()
            << " must be off with particleSource type inProcess: the coupled run"
            << " needs a fixed time step (the coupling interval)"
            << exit(FatalIOError);
    }
    // Paths relative to the case (the undecomposed one in parallel), as type file.
    const auto casePath = [&](const word& key, const fileName& def)
    {
        fileName f = srcDict.lookupOrDefault<fileName>(key, def);
        f.expand();
        if (!f.isAbsolute())
        {
            f = runTime.globalPath()/f;
        }
        return f;
    };
    if (!srcDict.found("demInput"))
    {
        FatalIOErrorInFunction(srcDict)
            << "entry 'demInput' missing in " << srcDict.name()
            << " (the LIGGGHTS input script, e.g. demInput \"in.dem\")"
            << exit(FatalIOError);
    }
    const fileName demInput = casePath("demInput", "");
    if (!isFile(demInput))
    {
        FatalIOErrorInFunction(srcDict)
            << "entry 'demInput' in " << srcDict.name() << ": '" << demInput
            << "' is not a file" << exit(FatalIOError);
    }
    demRun.input = demInput;
    demRun.log = casePath("demLog", "log.liggghts");
    if (srcDict.found("demScreen"))
    {
        const fileName screen = srcDict.get<fileName>("demScreen");
        demRun.screen = screen == "none" ? std::string("none") : std::string(casePath("demScreen", ""));
    }
    if (srcDict.found("demVariables"))
    {
        // -var NAME VALUE for the input script (strings or numbers as written).
        const dictionary& vars = srcDict.subDict("demVariables");
        for (const entry& e : vars)
        {
            if (e.isDict() || e.stream().size() != 1)
            {
                FatalIOErrorInFunction(vars)
                    << "entry '" << e.keyword() << "' in " << vars.name()
                    << " must be one word or number" << exit(FatalIOError);
            }
            OStringStream value;
            const token& t = e.stream()[0];
            if (t.isNumber())
            {
                value.precision(17);
                value << t.number();
            }
            else if (t.isStringType())
            {
                value << t.stringToken();
            }
            else
            {
                FatalIOErrorInFunction(vars)
                    << "entry '" << e.keyword() << "' in " << vars.name()
                    << " must be one word or number" << exit(FatalIOError);
            }
            demRun.variables.emplace_back(std::string(e.keyword()), std::string(value.str()));
        }
    }

    // MPI: OpenFOAM initialises it only with -parallel; LIGGGHTS always needs it.
    int mpiUp = 0;
    MPI_Initialized(&mpiUp);
    if (!mpiUp)
    {
        MPI_Init(&argc, &argv);
        ownMpi = true;
    }
    int worldSize = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &worldSize);
    if (worldSize != Pstream::nProcs())
    {
        FatalErrorInFunction
            << "particleSource type inProcess: " << worldSize << " MPI processes but "
            << Pstream::nProcs() << " OpenFOAM process(es): run under mpirun with -parallel"
            << " (a decomposed case), or without mpirun" << exit(FatalError);
    }

    // This process's cells: the DEM particles near them come here.
    pcdd::foam::RankBox box;
    if (mesh.nCells() > 0)
    {
        const boundBox bb(mesh.points(), false);   // local, not reduced
        for (direction k = 0; k < 3; ++k)
        {
            box.lo[k] = bb.min()[k];
            box.hi[k] = bb.max()[k];
        }
        box.empty = false;
    }
    pcdd::foam::InProcessSettings s;
    s.cfd_time_step = runTime.deltaTValue();
    // The start time (the exact uniform/time value of a resumed run): the handshake stops
    // both sides if the DEM input starts from another time (doc/restart.md).
    s.start_time = runTime.value();
    s.drag_law = drag.name();
    s.porosity_source = drag.kernelPorosity() ? "kernel" : "cell";
    inProcess = new pcdd::foam::InProcessParticleSource
    (
        s, MPI_COMM_WORLD, box, coupling.quasi2D() ? 2 : 3
    );
    particleSource.reset(inProcess);
    coupling.setDistributed(&inProcess->distribution());
    Info<< "pcddFoam: coupled DEM in this process: LIGGGHTS input " << demInput
        << ", log " << demRun.log.c_str() << ", gas step " << s.cfd_time_step
        << " s, drag law " << s.drag_law.c_str() << ", porosity "
        << s.porosity_source.c_str() << endl;
}
