/*---------------------------------------------------------------------------*\
  pcdd — drag law selection for the gas solver (issue 4, doc/design.md §1.2)

  In constant/pcddProperties:
      dragModel   Ergun;          // any name of pcdd::drag_law_names()
      ErgunCoeffs                 // optional <name>Coeffs sub-dictionary
      {
          porosity    cell;       // cell | kernel: which porosity the law is fed
          viscousConstant 150;    // the law's own coefficients (published values
                                  // by default; pcdd_drag_beta --coefficients)
      }
  The law itself is pcdd::make_drag_law(name, coefficients) from core/; an unknown
  name is a FatalIOError that lists the known names, an unknown entry in
  <name>Coeffs one naming the entry and the dictionary, a coefficient out of its
  range one naming it, the range and the value.
\*---------------------------------------------------------------------------*/

#ifndef pcddDragModel_H
#define pcddDragModel_H

#include "dictionary.H"
#include "pcdd/drag_law.hpp"

#include <memory>

namespace Foam
{
namespace pcddFoam
{

class dragModel
{
public:

    explicit dragModel(const dictionary& dict);

    const word& name() const { return name_; }
    bool kernelPorosity() const { return kernel_; }
    //- The <name>Coeffs dictionary (empty if absent).
    const dictionary& coeffs() const { return *coeffs_; }

    //- β [kg/s] for one particle; a bad argument is a FatalError naming the
    //  particle and the argument.
    scalar beta
    (
        label particle,
        scalar porosity,
        scalar slip,
        scalar diameter,
        scalar rho,
        scalar mu
    ) const;

    //- β [kg/s] of n particles (pcdd::DragLaw::beta_many: one pass, vectorised where the
    //  law has a vectorised form); a bad argument is the FatalError of beta() for the first
    //  particle that has one.
    void betaMany(const ::pcdd::DragInputs& in, double* beta) const;

private:

    word name_;
    bool kernel_ = false;
    const dictionary* coeffs_ = nullptr;
    std::unique_ptr<::pcdd::DragLaw> law_;
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
