#pragma once
// PCDD's β for many particles on Google Highway's vectors (pcdd_beta_lanes.cpp), behind
// pcdd::drag::PCDD::beta_many.
#include <cstddef>

#include "pcdd/drag_law.hpp"

namespace pcdd::detail {

// β = 3π μ d ε^−1.7 [1 + 0.15 (Re/ε)^0.687], Re = ρ |w| d / μ, for the first *done particles
// of `in` (whole blocks of the vector width; the rest is the caller's); returns in.n, or the
// index of the first particle whose input pcdd::validate refuses (*done then unspecified).
std::size_t pcdd_beta_lanes(const DragInputs& in, double* beta, std::size_t* done);

}  // namespace pcdd::detail
