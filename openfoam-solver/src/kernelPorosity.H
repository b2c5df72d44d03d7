/*---------------------------------------------------------------------------*\
  pcdd — kernel porosity at the particles on the gas side (doc/design.md §1.1)

  For particle sources that do not bring their own kernel porosity (the fixed
  bed from a file); the LIGGGHTS coupling computes it on the DEM side.
  Uses pcdd::KernelPorosityEstimator (core) with mirror particles across every
  planar wall patch of the mesh (type wall). Settings, in the drag law's
  <name>Coeffs dictionary next to 'porosity kernel':
      h             135e-6;   // smoothing length [m] (doc/design.md default 2.5 d_p)
      kernel        quintic;  // optional: quintic (default), wendlandC2, wendlandC4
      lambda        1;        // explicit λ, or
      fillingRatio  0.49;     // ε_ts: λ calibrated so that mean(1 − ε_i) = ε_ts
      porosityFloor 0.36;     // optional clamp (default: core's)
  Quasi-2D: the 2D kernel, slab thickness t from pcddProperties.
\*---------------------------------------------------------------------------*/

#ifndef pcddKernelPorosity_H
#define pcddKernelPorosity_H

#include "fvMesh.H"
#include "pcdd/foam/particle_source.hpp"
#include "pcdd/porosity_estimator.hpp"

#include <memory>
#include <vector>

namespace Foam
{
namespace pcddFoam
{

class kernelPorosity
{
public:

    kernelPorosity
    (
        const fvMesh& mesh,
        const dictionary& coeffs,
        bool quasi2D,
        scalar slabThickness
    );

    //- ε_i of every particle (same on all processes; replicated set).
    void compute(const ::pcdd::foam::ParticleSet& set, std::vector<double>& eps);

    scalar lambda() const { return lambda_; }

private:

    const dictionary& coeffs_;
    std::unique_ptr<::pcdd::KernelPorosityEstimator> estimator_;
    bool calibrate_ = false;
    scalar fillingRatio_ = 0;
    scalar lambda_ = 1;
};

} // End namespace pcddFoam
} // End namespace Foam

#endif
