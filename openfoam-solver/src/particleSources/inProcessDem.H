/*---------------------------------------------------------------------------*\
Class
    Foam::pcddFoam::inProcessDem

Description
    particleSource { type inProcess; demInput "in.dem"; demLog "log.liggghts";
                     demScreen none; demVariables { nsteps 800; } }

    The DEM in this process: pcddFoam loads the in-process DEM library (in-process/,
    pcdd::foam::InProcessDem), which creates a LIGGGHTS instance on the solver's ranks and
    reads demInput; the input's fix coupling/pcdd (transport inprocess) then drives the gas
    steps (run()). Each particle goes to the ranks whose cells it overlaps (distribution()).
    In a serial run pcddFoam initialises MPI itself (OpenFOAM does only with -parallel) and
    finalises it when this source goes.
\*---------------------------------------------------------------------------*/

#ifndef pcddInProcessDem_H
#define pcddInProcessDem_H

#include "particleSourceModel.H"
#include "pcdd/foam/in_process_dem.hpp"
#include "pcdd/foam/in_process_particle_source.hpp"

namespace Foam
{
namespace pcddFoam
{

class inProcessDem : public particleSourceModel
{
    const fvMesh& mesh_;
    particleSourceContext context_;
    ::pcdd::coupling::DemRunSettings demRun_;
    std::unique_ptr<::pcdd::foam::InProcessDem> library_;
    std::unique_ptr<::pcdd::foam::InProcessParticleSource> source_;
    bool ownMpi_ = false;  // MPI_Init called here (a serial run: OpenFOAM did not)

public:

    TypeName("inProcess");

    inProcessDem
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const particleSourceContext& context
    );
    ~inProcessDem() override;

    ::pcdd::foam::ParticleSource* source() override { return source_.get(); }
    bool coupledDem() const override { return true; }
    // MPI, this rank's cells, the in-process source.
    void start() override;
    const ::pcdd::foam::DistributedParticles* distribution() const override;
    bool drivesTimeLoop() const override { return true; }
    // Runs the DEM input to its end; it must cover the gas solver's time exactly.
    void run(const particleSourceTimeLoop& loop) override;
    // The DEM said goodbye when its instance was deleted at the end of run().
    void finish() override {}
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
