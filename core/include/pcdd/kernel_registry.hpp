#pragma once
// The smoothing kernels of the porosity estimator, by name (doc/design.md §1.1). A kernel is
// a traits type (kernel_traits.hpp) in its own header; listing it here makes it selectable
// everywhere (pcdd::PorosityOptions::kernel, fix porosity/kernel's keyword 'kernel', pcddFoam's
// 'kernel' entry) and compiles its scalar and vectorised pair sums. The first is the default.
#include "pcdd/kernel_quintic.hpp"
#include "pcdd/kernel_traits.hpp"
#include "pcdd/kernel_wendland.hpp"

namespace pcdd {

using Kernels = KernelTypeList<QuinticTraits, WendlandC2Traits, WendlandC4Traits>;

}  // namespace pcdd
