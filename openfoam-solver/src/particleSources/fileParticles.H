/*---------------------------------------------------------------------------*\
Class
    Foam::pcddFoam::fileParticles

Description
    particleSource { type file; file "bed.dat"; }: a fixed bed read from a file
    (pcdd::foam::FileParticleSource: x y z d per line; relative to the case).

    particleSource { type none; }: no particles (fileParticles.C registers both).
\*---------------------------------------------------------------------------*/

#ifndef pcddFileParticles_H
#define pcddFileParticles_H

#include "particleSourceModel.H"
#include "pcdd/foam/file_particle_source.hpp"

namespace Foam
{
namespace pcddFoam
{

class fileParticles : public particleSourceModel
{
    std::unique_ptr<::pcdd::foam::FileParticleSource> source_;

public:

    TypeName("file");

    fileParticles
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const particleSourceContext& context
    );

    ::pcdd::foam::ParticleSource* source() override { return source_.get(); }
};

class noParticles : public particleSourceModel
{
public:

    TypeName("none");

    noParticles
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const particleSourceContext& context
    );

    ::pcdd::foam::ParticleSource* source() override { return nullptr; }
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
