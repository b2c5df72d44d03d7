/*---------------------------------------------------------------------------*\
Application
    pcddFoam

Description
    Volume-averaged incompressible gas ("model A", doc/design.md §1.4) with particles
    as a momentum sink:
        ∂ε/∂t + ∇·(ε u) = 0
        ∂(ε u)/∂t + ∇·(ε u u) = −ε ∇p − S_p/ρ + ∇·(ε τ/ρ) + ε g
    (p kinematic, as in OpenFOAM's incompressible solvers). PIMPLE/PISO as in
    pimpleFoam; momentum transport selected in constant/turbulenceProperties
    (laminar by default), weighted by ε as in DPMFoam.
    Drag is semi-implicit: Σ w β / (ρ V') in the matrix diagonal, the
    particle-velocity part explicit and carried in the face fluxes as DPMFoam
    does. Particles come from a pcdd::foam::ParticleSource (a fixed bed from a
    file here; LIGGGHTS in the coupling); cell porosity, deposition and
    interpolation use exact disc ∩ cell overlaps (quasi-2D) or sampled sphere
    overlaps (3D). Drag laws come from pcdd::core by name.
    With ε = 1 and no particles the algorithm is pimpleFoam's.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "OFstream.H"
#include "reverseLinear.H"

#include "halfCellFaces.H"
#include "particleMeshCoupling.H"
#include "gasAtLastParticles.H"
#include "kernelPorosity.H"
#include "pcddDragModel.H"
#include "knownEntries.H"
#include "particleSourceCalls.H"
#include "particleSourceModel.H"
#include "pcdd/foam/fp_traps.hpp"
#include "pcdd/foam/resumed_record.hpp"
#include "pcdd/errors.hpp"
#include "pcdd/coupling/yield_when_idle.hpp"
#include "pcdd/coupling/singleton_mpi_startup.hpp"
#include "pcdd/coupling/mpi_idle_wait.hpp"
#include "pcdd/foam/keep_heap.hpp"

int main(int argc, char *argv[])
{
    // Freed field temporaries stay in the heap for the next step instead of going back to the
    // kernel and faulting in again (keep_heap.hpp): no change to any number.
    pcdd::foam::keep_heap();

    // Before MPI_Init (argList with -parallel, or the in-process DEM source): ranks that wait
    // for the coupled DEM (or for the master, which talks to it) yield their core.
    pcdd::coupling::default_mpi_yield_when_idle();
    // Started without mpirun (the in-process DEM initialises MPI as a singleton): MPI_Init
    // without orted and UCX.
    pcdd::coupling::default_singleton_mpi_startup();

    argList::addNote
    (
        "Volume-averaged incompressible gas with PCDD particle drag"
        " (pcdd, model A)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createParticles.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    // The end of a gas step once the particles' impulses are known (exchangeParticles.H): the
    // deficit deposit and the momentum record of the step of time exchangeTime. With the
    // concurrent scheme it is deferred into the next step (exchangePending), which runs it
    // right after it has sent the DEM its gas data (updateParticles.H): the DEM, which sent its
    // impulses and then at once its new state, then waits only for the reply. It needs only
    // that step's drag, weights and impulses, and runs before the next step maps its
    // particles; a write time and the last step are never deferred (the fields written and
    // the records of a finished run are complete).
    scalar exchangeTime = 0;
    bool exchangeLogged = false;
    bool exchangePending = false;
    const std::vector<pcdd::foam::Vec3>* exchangeImpulses = nullptr;  // null: the source's
    std::vector<pcdd::foam::Vec3> deferredImpulses;  // the deferred step's (the next state
                                                     // may reorder the source's)
    const auto exchangeStep = [&]()
    {
        #include "exchangeParticles.H"
        exchangePending = false;
        exchangeImpulses = nullptr;
    };

    // One gas step in two parts: up to the gas data at the particles, and the rest once the
    // particles' impulses are known. The time loop below runs them back to back; with the
    // in-process DEM, its fix coupling/pcdd calls them (runInProcess.H).
    const auto gasStep = [&]()
    {
        #include "readTimeControls.H"
        #include "logStep.H"
        #include "gasCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        if (logStep)
        {
            Info<< "Time = " << runTime.timeName() << nl << endl;
        }

        laminarTransport.correct();

        #include "updateParticles.H"

        // --- Pressure-velocity PIMPLE corrector loop
        while (quietUnlessLogged([&] { return pimple.loop(); }))
        {
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        #include "reportParticles.H"
    };
    const auto finishStep = [&]()
    {
        exchangeTime = runTime.value();
        exchangeLogged = logStep;
        const bool lastStep =
            runTime.value() + 0.5*runTime.deltaTValue() > runTime.endTime().value();
        const std::vector<pcdd::foam::Vec3>* received =
            particleSource ? particleSource->impulse_received() : nullptr;
        if (concurrentScheme && received && !runTime.writeTime() && !lastStep)
        {
            deferredImpulses = *received;
            exchangeImpulses = &deferredImpulses;
            exchangePending = true;
        }
        else
        {
            exchangeStep();
        }

        runTime.write();

        if (logStep)
        {
            runTime.printExecutionTime(Info);
        }
    };

    Info<< "\nStarting time loop\n" << endl;

    if (particleSources->drivesTimeLoop())
    {
        // The in-process DEM: its fix coupling/pcdd calls the two parts of each gas step.
        particleSources->run
        ({
            [&]() { return runTime.run(); },
            [&]()
            {
                OStringStream os;
                os  << "endTime " << runTime.endTime().value() << " s, deltaT "
                    << runTime.deltaTValue() << " s";
                return std::string(os.str());
            },
            initialParticles,
            gasStep,
            finishStep
        });
    }
    else
    {
        while (runTime.run())
        {
            gasStep();
            finishStep();
        }
    }
    if (exchangePending)
    {
        exchangeStep();  // a run stopped before its last step (never deferred)
    }
    particleSources->finish();
    if (concurrentScheme)
    {
        Info<< "pcddFoam: concurrent scheme: " << concurrentReused << " of "
            << concurrentSteps << " steps sent the gas at the last step's particles before"
            << " mapping the new ones" << endl;
    }

    Info<< "End\n" << endl;

    // Before the other objects go: the in-process DEM finalises the MPI it initialised.
    particleSources.clear();

    return 0;
}
