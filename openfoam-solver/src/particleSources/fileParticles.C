#include "fileParticles.H"

#include "Time.H"
#include "addToRunTimeSelectionTable.H"
#include "pcdd/errors.hpp"

namespace Foam
{
namespace pcddFoam
{

defineTypeNameAndDebug(fileParticles, 0);
addToRunTimeSelectionTable(particleSourceModel, fileParticles, dictionary);
defineTypeNameAndDebug(noParticles, 0);
addToRunTimeSelectionTable(particleSourceModel, noParticles, dictionary);

namespace
{
const char* const notCoupled = "a particle source that is not a coupled DEM has no coupling scheme";
}

fileParticles::fileParticles
(
    const fvMesh& mesh,
    const dictionary& dict,
    const particleSourceContext& context
)
:
    particleSourceModel(dict)
{
    checkEntries(wordList({"type", "file"}));
    fileName file = dict.get<fileName>("file");
    file.expand();
    if (!file.isAbsolute())
    {
        // Relative to the case (the undecomposed one in parallel).
        file = mesh.time().globalPath()/file;
    }
    try
    {
        source_.reset(new ::pcdd::foam::FileParticleSource(file));
    }
    catch (const ::pcdd::InvalidArgument& e)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'file' in " << dict.name() << ": " << e.what() << exit(FatalIOError);
    }
    checkCouplingScheme(context, false, notCoupled);
}

noParticles::noParticles
(
    const fvMesh&,
    const dictionary& dict,
    const particleSourceContext& context
)
:
    particleSourceModel(dict)
{
    checkEntries(wordList({"type"}));
    checkCouplingScheme(context, false, notCoupled);
}

} // End namespace pcddFoam
} // End namespace Foam
