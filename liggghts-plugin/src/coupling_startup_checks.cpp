#include "coupling_startup_checks.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "atom.h"
#include "fix_cohesion_hamaker.h"
#include "fix_property_global.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair_gran.h"
#include "pcdd/errors.hpp"
#include "pcdd/number_text.hpp"
#include "pcdd/stability.hpp"

using namespace LAMMPS_NS;

namespace pcdd::liggghts {
namespace {

constexpr const char* kCaller = "fix coupling/pcdd";

// The lightest particle of each type (index 1..ntypes), over all ranks: its mass and radius.
// mass = +inf for a type without particles.
struct Lightest {
  std::vector<double> mass, radius;
};

Lightest lightest_per_type(LAMMPS* lmp) {
  Atom* atom = lmp->atom;
  const int ntypes = atom->ntypes;
  std::vector<double> m(ntypes + 1, std::numeric_limits<double>::infinity()), r(ntypes + 1, 0.0);
  for (int i = 0; i < atom->nlocal; ++i) {
    const int t = atom->type[i];
    if (atom->rmass[i] < m[t]) {
      m[t] = atom->rmass[i];
      r[t] = atom->radius[i];
    }
  }
  Lightest out;
  out.mass.resize(ntypes + 1);
  out.radius.assign(ntypes + 1, 0.0);
  MPI_Allreduce(m.data(), out.mass.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, lmp->world);
  // The radius of the lightest particle: only ranks holding that mass contribute (ties: the
  // largest radius among them, the conservative choice for no model here).
  for (int t = 1; t <= ntypes; ++t)
    if (m[t] != out.mass[t]) r[t] = 0.0;
  MPI_Allreduce(r.data(), out.radius.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, lmp->world);
  return out;
}

FixPropertyGlobal* property(LAMMPS* lmp, const char* name, const char* kind, int n1, int n2) {
  // errflag false: nullptr when the script does not define it.
  return static_cast<FixPropertyGlobal*>(
      lmp->modify->find_fix_property(name, "property/global", kind, n1, n2, kCaller, false));
}

std::string types(int i, int j) { return "types " + std::to_string(i) + "-" + std::to_string(j); }

}  // namespace

double characteristic_velocity(LAMMPS* lmp, double fallback, bool& found) {
  FixPropertyGlobal* v = property(lmp, "characteristicVelocity", "scalar", 0, 0);
  found = v != nullptr;
  return found ? v->compute_scalar() : fallback;
}

TimeScale contact_time_scale(LAMMPS* lmp, double impact_velocity) {
  TimeScale out;
  auto* pair = dynamic_cast<PairGran*>(lmp->force->pair);
  if (!pair) {
    out.note = "no pair_style gran: no particle contacts to check";
    return out;
  }
  std::string model;
  for (const char* name : {"hooke/stiffness", "hooke", "hertz"})
    if (pair->contact_match("normal", name)) model = name;
  if (model.empty()) {
    out.note = "the pair gran normal model is none of hooke/stiffness, hooke, hertz: contact "
               "time not checked (LIGGGHTS' fix check/timestep/gran covers hertz-type models)";
    return out;
  }
  const int nt = lmp->atom->ntypes;
  const Lightest light = lightest_per_type(lmp);
  FixPropertyGlobal *kn = nullptr, *gn_abs = nullptr, *gn = nullptr, *ym = nullptr,
                    *pr = nullptr, *cor = nullptr;
  if (model == "hooke/stiffness") {
    kn = property(lmp, "kn", "peratomtypepair", nt, nt);
    gn_abs = property(lmp, "gamman_abs", "peratomtypepair", nt, nt);
    gn = property(lmp, "gamman", "peratomtypepair", nt, nt);
    if (!kn) {
      out.note = "model hooke/stiffness without fix property/global kn: contact time not checked";
      return out;
    }
  } else {
    ym = property(lmp, "youngsModulus", "peratomtype", nt, 0);
    pr = property(lmp, "poissonsRatio", "peratomtype", nt, 0);
    cor = property(lmp, "coefficientRestitution", "peratomtypepair", nt, nt);
    if (!ym || !pr || (model == "hooke" && !cor)) {
      out.note = "model " + model + " without youngsModulus/poissonsRatio" +
                 (model == "hooke" ? "/coefficientRestitution" : "") +
                 ": contact time not checked";
      return out;
    }
  }
  for (int i = 1; i <= nt; ++i)
    for (int j = i; j <= nt; ++j) {
      if (!std::isfinite(light.mass[i]) || !std::isfinite(light.mass[j])) continue;
      const double meff = effective_mass(light.mass[i], light.mass[j]);
      const double ri = light.radius[i], rj = light.radius[j];
      const double reff = ri * rj / (ri + rj);
      double tc = 0.0;
      std::string what;
      if (model == "hooke/stiffness") {
        const double k = kn->compute_array(i - 1, j - 1);
        // LIGGGHTS applies gamman_abs as the damping itself (absolute_damping on) and
        // gamman as damping per effective mass (off). The setting is not readable from
        // outside; the fix that the script defines tells which one is meant. With both (or
        // neither) defined the undamped time is used: shorter, so the check errs on the safe side.
        double gamma = 0.0;
        std::string damping = "undamped";
        if (gn_abs && !gn) {
          gamma = gn_abs->compute_array(i - 1, j - 1);
          damping = "gamman_abs " + number_text(gamma, 10) + " kg/s";
        } else if (gn && !gn_abs) {
          gamma = gn->compute_array(i - 1, j - 1) * meff;
          damping = "gamman*m_eff " + number_text(gamma, 10) + " kg/s";
        } else if (gn && gn_abs) {
          damping = "undamped (both gamman and gamman_abs defined)";
        }
        if (gamma >= 2.0 * std::sqrt(meff * k)) {
          damping += ", over-damped: undamped time used";
          gamma = 0.0;
        }
        tc = linear_contact_time_from_damping(k, gamma, meff);
        what = "kn " + number_text(k, 10) + " N/m, " + damping;
      } else {
        const double yi = ym->compute_vector(i - 1), yj = ym->compute_vector(j - 1);
        const double ni = pr->compute_vector(i - 1), nj = pr->compute_vector(j - 1);
        const double ystar = effective_youngs_modulus(yi, ni, yj, nj);
        if (model == "hertz") {
          tc = hertz_contact_time(meff, reff, ystar, impact_velocity);
          what = "Y* " + number_text(ystar, 10) + " Pa, R_eff " + number_text(reff, 10) + " m, elastic, impact velocity " +
                 number_text(impact_velocity, 10) + " m/s";
        } else {
          // LIGGGHTS' hooke: kn from Y* and its characteristicVelocity (which it requires;
          // impact_velocity only if there is none), damping from e.
          bool found = false;
          const double vc = characteristic_velocity(lmp, impact_velocity, found);
          const double e = cor->compute_array(i - 1, j - 1);
          const double sq = std::sqrt(reff);
          const double k =
              16.0 / 15.0 * sq * ystar * std::pow(15.0 * meff * vc * vc / (16.0 * sq * ystar), 0.2);
          tc = linear_contact_time(k, e, meff);
          what = "kn " + number_text(k, 10) + " N/m from Y* " + number_text(ystar, 10) + " Pa at characteristic velocity " +
                 number_text(vc, 10) + " m/s, restitution " + number_text(e, 10);
        }
      }
      if (tc < out.value) {
        out.available = true;
        out.value = tc;
        out.what = "pair gran model " + model + ", " + types(i, j) + ", m_eff " + number_text(meff, 10) +
                   " kg, " + what;
      }
    }
  if (!out.available) out.note = "no particles: contact time not checked";
  return out;
}

TimeScale vdw_time_scale_at_h0(LAMMPS* lmp) {
  FixCohesionHamaker* vdw = nullptr;
  for (int k = 0; k < lmp->modify->nfix && !vdw; ++k)
    vdw = dynamic_cast<FixCohesionHamaker*>(lmp->modify->fix[k]);
  if (!vdw) {
    TimeScale out;
    out.note = "no fix cohesion/hamaker";
    return out;
  }
  return vdw_time_scale_at_h0(lmp, *vdw);
}

TimeScale vdw_time_scale_at_h0(LAMMPS* lmp, const FixCohesionHamaker& fix) {
  TimeScale out;
  const FixCohesionHamaker* vdw = &fix;
  const int nt = lmp->atom->ntypes;
  const Lightest light = lightest_per_type(lmp);
  for (int i = 1; i <= nt; ++i)
    for (int j = i; j <= nt; ++j) {
      if (!std::isfinite(light.mass[i]) || !std::isfinite(light.mass[j])) continue;
      const HamakerParameters& law = vdw->pair_law(i, j);
      if (!(law.hamaker_constant > 0.0)) continue;
      const double meff = effective_mass(light.mass[i], light.mass[j]);
      const double k = vdw_stiffness_at_h0(light.radius[i], light.radius[j], law);
      const double t = vdw_time_scale(meff, k);
      if (t < out.value) {
        out.available = true;
        out.value = t;
        out.what = "particle-particle, " + types(i, j) + ", A " + number_text(law.hamaker_constant, 10) +
                   " J, H0 " + number_text(law.h0, 10) + " m, k_vdW " + number_text(k, 10) + " N/m, m_eff " + number_text(meff, 10) + " kg";
      }
    }
  for (const auto& wall : vdw->walls()) {
    if (!(wall.law.hamaker_constant > 0.0)) continue;
    for (int i = 1; i <= nt; ++i) {
      if (!std::isfinite(light.mass[i])) continue;
      const double k = vdw_wall_stiffness_at_h0(light.radius[i], wall.law);
      const double t = vdw_time_scale(light.mass[i], k);
      if (t < out.value) {
        out.available = true;
        out.value = t;
        out.what = "particle-wall, type " + std::to_string(i) + ", A " +
                   number_text(wall.law.hamaker_constant, 10) + " J, H0 " + number_text(wall.law.h0, 10) + " m, k_vdW " +
                   number_text(k, 10) + " N/m, m " + number_text(light.mass[i], 10) + " kg";
      }
    }
  }
  if (!out.available) out.note = "fix cohesion/hamaker with all Hamaker constants 0";
  return out;
}

}  // namespace pcdd::liggghts
