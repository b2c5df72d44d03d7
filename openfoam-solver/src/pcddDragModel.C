#include "pcddDragModel.H"
#include "knownEntries.H"

#include "error.H"
#include "pcdd/errors.hpp"

namespace Foam
{
namespace pcddFoam
{

dragModel::dragModel(const dictionary& dict)
{
    if (!dict.found("dragModel"))
    {
        wordList names;
        for (const auto& n : ::pcdd::drag_law_names()) names.append(word(n));
        FatalIOErrorInFunction(dict)
            << "entry 'dragModel' missing in " << dict.name()
            << "; known drag laws: " << names << exit(FatalIOError);
    }
    name_ = dict.get<word>("dragModel");
    const std::vector<::pcdd::DragCoefficient>* declared = nullptr;
    try
    {
        declared = &::pcdd::drag_law_coefficients(name_);
    }
    catch (const ::pcdd::InvalidArgument& e)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'dragModel' in " << dict.name() << ": unknown drag law '"
            << name_ << "' (" << e.what() << ")" << exit(FatalIOError);
    }

    const dictionary& coeffs = dict.optionalSubDict(name_ + "Coeffs");
    coeffs_ = &coeffs;
    if (dict.isDict(name_ + "Coeffs"))
    {
        // porosity here, the kernel's entries read by kernelPorosity, the law's own
        // coefficients below.
        wordList known({"porosity", "h", "kernel", "lambda", "fillingRatio", "porosityFloor"});
        for (const auto& c : *declared) known.append(word(c.name));
        checkKnownEntries(coeffs, known);
    }

    // The law's coefficients given in <name>Coeffs; the others keep their published values.
    ::pcdd::DragCoefficients given;
    for (const auto& c : *declared)
    {
        if (coeffs.found(c.name)) given[c.name] = coeffs.get<scalar>(c.name);
    }
    try
    {
        law_ = ::pcdd::make_drag_law(name_, given);
    }
    catch (const ::pcdd::InvalidArgument& e)
    {
        FatalIOErrorInFunction(coeffs)
            << "in " << coeffs.name() << ": " << e.what() << exit(FatalIOError);
    }

    const word porosity = coeffs.lookupOrDefault<word>("porosity", "cell");
    if (porosity == "kernel")
    {
        kernel_ = true;
    }
    else if (porosity != "cell")
    {
        FatalIOErrorInFunction(coeffs)
            << "entry 'porosity' in " << coeffs.name() << " is '" << porosity
            << "'; valid: cell kernel" << exit(FatalIOError);
    }
    Info<< "pcddFoam: drag law " << name_;
    const char* sep = " (";
    for (const auto& kv : law_->coefficients())
    {
        Info<< sep << kv.first.c_str() << " " << kv.second;
        sep = ", ";
    }
    Info<< (law_->coefficients().empty() ? "" : ")") << " fed the "
        << (kernel_ ? "particle's kernel" : "cell") << " porosity" << endl;
}


scalar dragModel::beta
(
    label particle,
    scalar porosity,
    scalar slip,
    scalar diameter,
    scalar rho,
    scalar mu
) const
{
    try
    {
        return law_->beta({porosity, slip, diameter, rho, mu});
    }
    catch (const ::pcdd::InvalidArgument& e)
    {
        FatalErrorInFunction
            << "drag law " << name_ << ", particle " << particle
            << ": " << e.what() << exit(FatalError);
    }
    return 0;
}

void dragModel::betaMany(const ::pcdd::DragInputs& in, double* beta) const
{
    const std::size_t bad = law_->beta_many(in, beta);
    if (bad < in.n)
    {
        const ::pcdd::DragInput one = in.at(bad);
        this->beta
        (
            label(bad), one.porosity, one.slip, one.diameter, one.gas_density,
            one.gas_viscosity
        );  // a FatalError naming the particle and the argument
        FatalErrorInFunction
            << "drag law " << name_ << ", particle " << label(bad)
            << ": refused by the law's many-particle form only" << exit(FatalError);
    }
}


} // End namespace pcddFoam
} // End namespace Foam
