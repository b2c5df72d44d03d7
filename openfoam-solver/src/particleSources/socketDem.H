/*---------------------------------------------------------------------------*\
Class
    Foam::pcddFoam::socketDem

Description
    particleSource { type socket; endpoint "tcp:127.0.0.1:0"; writeEndpoint "coupling.endpoint";
                     connectTimeout 30; readTimeout 60; }

    The DEM as another program (pcdd-liggghts): pcddFoam is the CFD participant of the
    coupling, listens at the endpoint (any of pcdd::coupling::transport_kinds()) and the DEM
    side connects and learns the gas step, the drag law, the porosity source and the coupling
    scheme at the handshake. Only the master talks to the peer; the other ranks get its data
    (replicated particles). The one source that can run the concurrent scheme.
\*---------------------------------------------------------------------------*/

#ifndef pcddSocketDem_H
#define pcddSocketDem_H

#include "particleSourceModel.H"
#include "pcdd/foam/socket_particle_source.hpp"

namespace Foam
{
namespace pcddFoam
{

class socketDem : public particleSourceModel
{
    ::pcdd::foam::SocketSourceSettings settings_;
    std::unique_ptr<::pcdd::foam::SocketParticleSource> source_;

public:

    TypeName("socket");

    socketDem
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const particleSourceContext& context
    );

    ::pcdd::foam::ParticleSource* source() override { return source_.get(); }
    bool coupledDem() const override { return true; }
    // Binds the endpoint and writes the endpoint file (the DEM side may connect from then on).
    void start() override;
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
