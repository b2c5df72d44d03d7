/*---------------------------------------------------------------------------*\
Class
    Foam::pcddFoam::particleSourceModel

Description
    Where pcddFoam's particles come from, selected by name as OpenFOAM's models are:

        particleSource { type file|none|socket|inProcess; ...its own entries... }

    in constant/pcddProperties. Each type is one class that reads (and checks) its own
    sub-dictionary, registered in the run-time selection table by its TypeName; a new type
    is its own .H/.C pair added to pcddFoam's sources. The solver asks the model for the
    particle source of its time loop (source()); a coupled DEM also tells it how the
    coupling runs (fixed time step, Courant check, the coupling schemes it can run), and
    the in-process DEM runs the time loop itself (drivesTimeLoop(), run()).

    Lifecycle: New() (entries read and checked, nothing started) -> start() (after the
    solver's start-up checks: bind a socket, load a library) -> the time loop -> finish().

SourceFiles
    particleSourceModel.C
\*---------------------------------------------------------------------------*/

#ifndef pcddParticleSourceModel_H
#define pcddParticleSourceModel_H

#include <functional>
#include <memory>
#include <string>

#include "autoPtr.H"
#include "dictionary.H"
#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "pcdd/foam/particle_source.hpp"

#include "pcdd/foam/distributed_particles.hpp"

namespace Foam
{
namespace pcddFoam
{

// What a particle source needs to know of the solver when it is created.
struct particleSourceContext
{
    word dragLaw;            // the drag law's name (a coupled DEM learns it)
    bool kernelPorosity;     // the drag law is fed the kernel porosity
    word couplingScheme;     // sequential | concurrent (pcddProperties couplingScheme)
    int dimensions;          // 2 (quasi-2D overlaps) or 3
};

// The steps of the time loop, for a source that runs it (the in-process DEM).
struct particleSourceTimeLoop
{
    std::function<bool()> more;               // runTime.run()
    std::function<std::string()> endText;     // "endTime ... s, deltaT ... s", for messages
    std::function<void()> initialParticles;   // the porosity before the first step
    std::function<void()> gasStep;            // up to the gas data at the particles
    std::function<void()> finishStep;         // the rest, once the impulses are known
};

class particleSourceModel
{
public:

    TypeName("particleSourceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleSourceModel,
        dictionary,
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const particleSourceContext& context
        ),
        (mesh, dict, context)
    );

    // The type pcddProperties' particleSource names, constructed from its sub-dictionary.
    static autoPtr<particleSourceModel> New
    (
        const fvMesh& mesh,
        const dictionary& pcddProperties,
        const particleSourceContext& context
    );

    explicit particleSourceModel(const dictionary& dict);
    virtual ~particleSourceModel() = default;

    // The source the time loop asks (nullptr: no particles). Valid after start().
    virtual ::pcdd::foam::ParticleSource* source() = 0;

    // A coupled DEM: the gas step is the coupling interval (fixed; the Courant check).
    virtual bool coupledDem() const { return false; }

    // After the solver's start-up checks: whatever the source must start (default none).
    virtual void start() {}

    // A source whose particles live on the ranks whose cells they overlap (not replicated):
    // the mesh coupling then works in its distributed mode. nullptr: replicated.
    virtual const ::pcdd::foam::DistributedParticles* distribution() const { return nullptr; }

    // The in-process DEM runs the time loop: run() replaces pcddFoam's own loop.
    virtual bool drivesTimeLoop() const { return false; }
    virtual void run(const particleSourceTimeLoop& loop);

    // End of the run (an orderly goodbye to a coupling peer).
    virtual void finish();

protected:

    // The particleSource sub-dictionary.
    const dictionary& dict_;

    // Refuses every entry that is not in `known` (misspelt optional ones would be ignored).
    void checkEntries(const wordList& known) const;

    // couplingScheme concurrent is refused unless the type can overlap the DEM with the gas
    // (concurrentCapable); `why` says why not.
    void checkCouplingScheme
    (
        const particleSourceContext& context,
        bool concurrentCapable,
        const std::string& why
    ) const;

    // A coupled DEM needs a fixed gas step (adjustTimeStep off).
    static void requireFixedTimeStep(const Time& runTime, const word& type);
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
