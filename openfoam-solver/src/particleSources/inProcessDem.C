#include "inProcessDem.H"

#include <mpi.h>

#include "OStringStream.H"
#include "Pstream.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"
#include "boundBox.H"
#include "pcdd/foam/fp_traps.hpp"

namespace Foam
{
namespace pcddFoam
{

defineTypeNameAndDebug(inProcessDem, 0);
addToRunTimeSelectionTable(particleSourceModel, inProcessDem, dictionary);

inProcessDem::inProcessDem
(
    const fvMesh& mesh,
    const dictionary& dict,
    const particleSourceContext& context
)
:
    particleSourceModel(dict),
    mesh_(mesh),
    context_(context)
{
    checkCouplingScheme
    (
        context, false,
        "with type inProcess the DEM runs in the gas solver's own thread and cannot overlap"
        " with it: use couplingScheme sequential"
    );
    checkEntries(wordList({"type", "demInput", "demLog", "demScreen", "demVariables"}));
    // The library now, so that a missing one is an input error before anything runs.
    try
    {
        library_.reset(new ::pcdd::foam::InProcessDem(::pcdd::foam::in_process_dem_library()));
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'type' in " << dict.name() << " is 'inProcess': " << e.what()
            << exit(FatalIOError);
    }
    const Time& runTime = mesh.time();
    requireFixedTimeStep(runTime, typeName);

    // Paths relative to the case (the undecomposed one in parallel), as type file.
    const auto casePath = [&](const word& key, const fileName& def)
    {
        fileName f = dict.lookupOrDefault<fileName>(key, def);
        f.expand();
        if (!f.isAbsolute())
        {
            f = runTime.globalPath()/f;
        }
        return f;
    };
    if (!dict.found("demInput"))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'demInput' missing in " << dict.name()
            << " (the LIGGGHTS input script, e.g. demInput \"in.dem\")"
            << exit(FatalIOError);
    }
    const fileName demInput = casePath("demInput", "");
    if (!isFile(demInput))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'demInput' in " << dict.name() << ": '" << demInput
            << "' is not a file" << exit(FatalIOError);
    }
    demRun_.input = demInput;
    demRun_.log = casePath("demLog", "log.liggghts");
    if (dict.found("demScreen"))
    {
        const fileName screen = dict.get<fileName>("demScreen");
        demRun_.screen =
            screen == "none" ? std::string("none") : std::string(casePath("demScreen", ""));
    }
    if (dict.found("demVariables"))
    {
        // -var NAME VALUE for the input script (strings or numbers as written).
        const dictionary& vars = dict.subDict("demVariables");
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
                // The characters themselves: an Ostream writes a string in quotes, which the
                // input script would then see (f_"eps", '"rule refeed"').
                demRun_.variables.emplace_back
                (
                    std::string(e.keyword()), std::string(t.stringToken())
                );
                continue;
            }
            else
            {
                FatalIOErrorInFunction(vars)
                    << "entry '" << e.keyword() << "' in " << vars.name()
                    << " must be one word or number" << exit(FatalIOError);
            }
            demRun_.variables.emplace_back(std::string(e.keyword()), std::string(value.str()));
        }
    }
}

inProcessDem::~inProcessDem()
{
    // The source holds MPI communicators: freed before MPI goes.
    source_.reset();
    if (ownMpi_)
    {
        MPI_Finalize();
    }
}

void inProcessDem::start()
{
    // MPI: OpenFOAM initialises it only with -parallel; LIGGGHTS always needs it.
    int mpiUp = 0;
    MPI_Initialized(&mpiUp);
    if (!mpiUp)
    {
        MPI_Init(nullptr, nullptr);
        ownMpi_ = true;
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
    ::pcdd::foam::RankBox box;
    if (mesh_.nCells() > 0)
    {
        const boundBox bb(mesh_.points(), false);   // local, not reduced
        for (direction k = 0; k < 3; ++k)
        {
            box.lo[k] = bb.min()[k];
            box.hi[k] = bb.max()[k];
        }
        box.empty = false;
    }
    const Time& runTime = mesh_.time();
    ::pcdd::foam::InProcessSettings s;
    s.cfd_time_step = runTime.deltaTValue();
    // The start time (the exact uniform/time value of a resumed run): the handshake stops
    // both sides if the DEM input starts from another time (doc/restart.md).
    s.start_time = runTime.value();
    s.drag_law = context_.dragLaw;
    s.porosity_source = context_.kernelPorosity ? "kernel" : "cell";
    source_.reset
    (
        new ::pcdd::foam::InProcessParticleSource(s, MPI_COMM_WORLD, box, context_.dimensions)
    );
    Info<< "pcddFoam: coupled DEM in this process: LIGGGHTS input " << demRun_.input.c_str()
        << ", log " << demRun_.log.c_str() << ", gas step " << s.cfd_time_step
        << " s, drag law " << s.drag_law.c_str() << ", porosity "
        << s.porosity_source.c_str() << endl;
}

const ::pcdd::foam::DistributedParticles* inProcessDem::distribution() const
{
    return source_ ? &source_->distribution() : nullptr;
}

void inProcessDem::run(const particleSourceTimeLoop& loop)
{
    // The DEM's fix coupling/pcdd (transport inprocess) calls the source at each coupling
    // step, which runs the gas step (advance) and finishes it (exchanged). The gas and the DEM
    // must cover the same time: a DEM asking for a step past endTime stops with an error (in
    // the DEM's ERROR, naming the coupling step and endTime); a DEM input that ends before
    // endTime is an error here. The solver's floating-point traps are on in its own steps,
    // off in LIGGGHTS (fp_traps.hpp).
    const int solverTraps = ::pcdd::foam::FpTraps::current();
    const auto trapped = [solverTraps](const std::function<void()>& step)
    {
        return [solverTraps, step]()
        {
            ::pcdd::foam::FpTraps on(solverTraps);
            step();
        };
    };
    source_->set_steps
    ({
        [solverTraps, more = loop.more]()
        {
            ::pcdd::foam::FpTraps on(solverTraps);
            return more();
        },
        loop.endText,
        trapped(loop.initialParticles),
        trapped(loop.gasStep),
        trapped(loop.finishStep)
    });
    try
    {
        ::pcdd::foam::FpTraps off(0);
        library_->run(MPI_COMM_WORLD, demRun_, *source_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "the in-process DEM (" << demRun_.input.c_str() << "): " << e.what()
            << exit(FatalError);
    }
    const label done = label(source_->coupling_steps());
    if (source_->aborted())
    {
        FatalErrorInFunction
            << "the in-process DEM (" << demRun_.input.c_str() << ") stopped with an error: "
            << source_->abort_reason().c_str() << exit(FatalError);
    }
    if (!source_->handshaken())
    {
        FatalErrorInFunction
            << "the DEM input " << demRun_.input.c_str() << " (log " << demRun_.log.c_str()
            << ") ended without coupling: it needs a fix coupling/pcdd with transport"
            << " inprocess and a run" << exit(FatalError);
    }
    if (source_->mid_step())
    {
        FatalErrorInFunction
            << "the DEM input " << demRun_.input.c_str() << " ended in the middle of coupling"
            << " step " << done + 1 << " (its run is not a whole number of gas steps)"
            << exit(FatalError);
    }
    const Time& runTime = mesh_.time();
    if (runTime.run())
    {
        FatalErrorInFunction
            << "the DEM input " << demRun_.input.c_str() << " ended after " << done
            << " coupling steps (t = " << runTime.value() << " s), but the gas solver's"
            << " endTime " << runTime.endTime().value() << " s (deltaT "
            << runTime.deltaTValue() << " s) needs more: make both cover the same time"
            << exit(FatalError);
    }
    Info<< "pcddFoam: the in-process DEM ran " << done << " coupling steps of "
        << source_->dem_steps_per_coupling() << " DEM steps" << endl;
}

} // End namespace pcddFoam
} // End namespace Foam
