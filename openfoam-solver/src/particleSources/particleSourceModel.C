#include "particleSourceModel.H"

#include "Time.H"
#include "knownEntries.H"
#include "particleSourceCalls.H"

namespace Foam
{
namespace pcddFoam
{

defineTypeNameAndDebug(particleSourceModel, 0);
defineRunTimeSelectionTable(particleSourceModel, dictionary);

namespace
{

// The registered types, "file | inProcess | none | socket", for messages.
std::string typeNames()
{
    std::string text;
    for (const word& name : particleSourceModel::dictionaryConstructorTablePtr_->sortedToc())
    {
        text += (text.empty() ? "" : " | ") + std::string(name);
    }
    return text;
}

} // End anonymous namespace

autoPtr<particleSourceModel> particleSourceModel::New
(
    const fvMesh& mesh,
    const dictionary& pcddProperties,
    const particleSourceContext& context
)
{
    if (!pcddProperties.found("particleSource"))
    {
        FatalIOErrorInFunction(pcddProperties)
            << "sub-dictionary 'particleSource' missing in " << pcddProperties.name()
            << " (type " << typeNames().c_str() << ")" << exit(FatalIOError);
    }
    const dictionary& dict = pcddProperties.subDict("particleSource");
    const word type = dict.get<word>("type");
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "entry 'type' in " << dict.name() << " is '" << type << "'; valid: "
            << typeNames().c_str() << exit(FatalIOError);
    }
    return cstrIter()(mesh, dict, context);
}

particleSourceModel::particleSourceModel(const dictionary& dict)
:
    dict_(dict)
{}

void particleSourceModel::run(const particleSourceTimeLoop&)
{
    FatalErrorInFunction
        << "particle source type " << dict_.get<word>("type")
        << " does not run the time loop" << exit(FatalError);
}

void particleSourceModel::finish()
{
    if (::pcdd::foam::ParticleSource* s = source())
    {
        sourceFinish(*s);
    }
}

void particleSourceModel::checkEntries(const wordList& known) const
{
    checkKnownEntries(dict_, known);
}

void particleSourceModel::checkCouplingScheme
(
    const particleSourceContext& context,
    bool concurrentCapable,
    const std::string& why
) const
{
    if (context.couplingScheme == "concurrent" && !concurrentCapable)
    {
        const dictionary& pcddProperties = dict_.parent();
        FatalIOErrorInFunction(pcddProperties)
            << "entry 'couplingScheme' in " << pcddProperties.name() << " is 'concurrent',"
            << " which needs particleSource type socket (the DEM as another program, running"
            << " while the gas solves); " << why.c_str() << exit(FatalIOError);
    }
}

void particleSourceModel::requireFixedTimeStep(const Time& runTime, const word& type)
{
    if (runTime.controlDict().lookupOrDefault<Switch>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "entry 'adjustTimeStep' in " << runTime.controlDict().name()
            << " must be off with particleSource type " << type << ": the coupled run"
            << " needs a fixed time step (the coupling interval)"
            << exit(FatalIOError);
    }
}

} // End namespace pcddFoam
} // End namespace Foam
