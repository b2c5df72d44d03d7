// Calls into the particle source that may fail because of a coupling peer (lost, time-out,
// handshake mismatch, protocol): each failure is a FatalError naming it (non-zero exit).
// Each is a scope of OpenFOAM's profiling (controlDict `profiling { active true; }`, written
// to <time>/uniform/profiling; README.md "Where the time goes"): with a coupled DEM they hold
// the transfers and the waits for the DEM.
#ifndef pcddParticleSourceCalls_H
#define pcddParticleSourceCalls_H

#include <exception>

#include "Time.H"
#include "profiling.H"
#include "pcdd/foam/particle_source.hpp"

namespace Foam
{
namespace pcddFoam
{

inline const ::pcdd::foam::ParticleSet& sourceParticles
(
    ::pcdd::foam::ParticleSource& source,
    const Time& runTime
)
{
    addProfiling(sourceParticles, "pcddFoam::source::particles");
    try
    {
        return source.particles(runTime.value(), runTime.deltaTValue());
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle source (" << source.describe().c_str() << ") at time "
            << runTime.timeName() << ": " << e.what() << exit(FatalError);
    }
    static const ::pcdd::foam::ParticleSet none;
    return none;
}

inline void sourceReceive
(
    ::pcdd::foam::ParticleSource& source,
    const ::pcdd::foam::GasAtParticles& gas,
    const Time& runTime
)
{
    addProfiling(sourceReceive, "pcddFoam::source::receive");
    try
    {
        source.receive(gas);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle source (" << source.describe().c_str() << ") at time "
            << runTime.timeName() << ": " << e.what() << exit(FatalError);
    }
}

// The concurrent coupling scheme's two halves of sourceReceive (particle_source.hpp).
inline void sourceSendGas
(
    ::pcdd::foam::ParticleSource& source,
    const ::pcdd::foam::GasAtParticles& gas,
    const Time& runTime
)
{
    addProfiling(sourceSendGas, "pcddFoam::source::sendGas");
    try
    {
        source.send_gas(gas);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle source (" << source.describe().c_str() << ") at time "
            << runTime.timeName() << ": " << e.what() << exit(FatalError);
    }
}

inline void sourceAwaitImpulses
(
    ::pcdd::foam::ParticleSource& source,
    const Time& runTime
)
{
    addProfiling(sourceAwaitImpulses, "pcddFoam::source::awaitImpulses");
    try
    {
        source.await_impulses();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle source (" << source.describe().c_str() << ") at time "
            << runTime.timeName() << ": " << e.what() << exit(FatalError);
    }
}

inline void sourceFinish(::pcdd::foam::ParticleSource& source)
{
    try
    {
        source.finish();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "particle source (" << source.describe().c_str()
            << ") at the end of the run: " << e.what() << exit(FatalError);
    }
}

} // End namespace pcddFoam
} // End namespace Foam

#endif
