#include "socketDem.H"

#include "Pstream.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"
#include "pcdd/coupling/mpi_idle_wait.hpp"

namespace Foam
{
namespace pcddFoam
{

defineTypeNameAndDebug(socketDem, 0);
addToRunTimeSelectionTable(particleSourceModel, socketDem, dictionary);

socketDem::socketDem
(
    const fvMesh& mesh,
    const dictionary& dict,
    const particleSourceContext& context
)
:
    particleSourceModel(dict)
{
    checkCouplingScheme(context, true, "");
    checkEntries(wordList({"type", "endpoint", "writeEndpoint", "connectTimeout", "readTimeout"}));
    const Time& runTime = mesh.time();
    requireFixedTimeStep(runTime, typeName);

    if (!dict.found("endpoint"))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'endpoint' missing in " << dict.name()
            << " (e.g. endpoint \"tcp:127.0.0.1:0\"; or \"unix:PATH\")"
            << exit(FatalIOError);
    }
    settings_.endpoint = dict.get<string>("endpoint");
    if (dict.found("writeEndpoint"))
    {
        fileName file = dict.get<fileName>("writeEndpoint");
        file.expand();
        if (!file.isAbsolute())
        {
            file = runTime.globalPath()/file;
        }
        settings_.endpoint_file = file;
    }
    const auto timeout = [&](const word& key, scalar def)
    {
        const scalar t = dict.lookupOrDefault<scalar>(key, def);
        if (!(t > 0))
        {
            FatalIOErrorInFunction(dict)
                << "entry '" << key << "' in " << dict.name()
                << " must be > 0 [s], got " << t << exit(FatalIOError);
        }
        return t;
    };
    settings_.connect_timeout = timeout("connectTimeout", 30);
    settings_.read_timeout = timeout("readTimeout", 60);
    settings_.cfd_time_step = runTime.deltaTValue();
    // The start time (the exact uniform/time value of a resumed run): the handshake stops
    // both sides if the DEM side starts from another time (doc/restart.md).
    settings_.start_time = runTime.value();
    settings_.drag_law = context.dragLaw;
    settings_.porosity_source = context.kernelPorosity ? "kernel" : "cell";
    settings_.coupling_scheme = context.couplingScheme;
}

void socketDem::start()
{
    // Only the master talks to the peer; the others get its data (replicated particles).
    ::pcdd::foam::Replication replication;
    replication.master = Pstream::master();
    if (Pstream::parRun())
    {
        replication.broadcast = [](std::vector<double>& v)
        {
            // The other ranks have waited here while the master talked to the DEM side (a
            // gas step or a DEM interval): they sleep rather than spin (mpi_idle_wait.hpp).
            // OpenFOAM's world communicator is MPI_COMM_WORLD.
            ::pcdd::coupling::wait_for_root_idle(MPI_COMM_WORLD);
            List<scalar> l(label(v.size()));
            forAll(l, i)
            {
                l[i] = v[i];
            }
            Pstream::scatter(l);
            v.assign(l.cbegin(), l.cend());
        };
    }
    try
    {
        source_.reset(new ::pcdd::foam::SocketParticleSource(settings_, std::move(replication)));
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_)
            << "entry 'endpoint' (or 'writeEndpoint', or the run's token file: "
            << "coupling/include/pcdd/coupling/run_token.hpp) in " << dict_.name()
            << ": " << e.what() << exit(FatalIOError);
    }
    Info<< "pcddFoam: coupled DEM over a socket: listening at "
        << source_->endpoint().c_str() << ", gas step " << settings_.cfd_time_step
        << " s, drag law " << settings_.drag_law.c_str() << ", porosity "
        << settings_.porosity_source.c_str() << endl;
}

} // End namespace pcddFoam
} // End namespace Foam
