#include "fix_porosity_kernel.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "keyword_parsing.hpp"
#include "memory.h"
#include "neighbor.h"
#include "pcdd/errors.hpp"
#include "pcdd/kernel.hpp"
#include "pcdd/number_text.hpp"
#include "update.h"
#include "restart_record.hpp"
#include "wall_keyword.hpp"
#include "pcdd/constants.hpp"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace pcdd::liggghts {
namespace {
const char* const kStyle = "fix porosity/kernel";

// pcdd::core names its option fields; tell the user the keyword instead.
std::string keyword_of(const std::string& field) {
  if (field == "slab_thickness") return "thickness";
  if (field == "porosity_floor") return "floor";
  if (field == "slab_normal_axis") return "normal";
  if (field == "filling_ratio") return "fill";
  return field;
}

int axis_of(const std::string& word) { return word == "x" ? 0 : word == "y" ? 1 : word == "z" ? 2 : -1; }

// Sensible ranges (doc: "Checks"). h in mean particle diameters of the group (h means the same
// width for every kernel, pcdd/kernel_wendland.hpp): below 1 the support (3h for the quintic)
// reaches only touching neighbours and epsilon_i jumps with each of them; above 10 it averages
// over clusters (3h = 30 d) and costs ~(3h/d)^dim neighbours per particle; the
// usual choice is 2.5 d (doc/design.md §1.1). lambda: the kernel integrates to 1, so for a fill
// that fills its box lambda is 1 within tens of percent (walls without mirrors, thin beds); a
// factor 10 either way means that the kernel sums and the filling ratio do not describe the
// same bed (units of h or thickness, a box much larger than the bed, keyword 'fill').
constexpr double kHMinDiameters = 1.0, kHMaxDiameters = 10.0;
constexpr double kLambdaMin = 0.1, kLambdaMax = 10.0;
}  // namespace

FixPorosityKernel::FixPorosityKernel(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  KeywordReader in(error, kStyle, narg, arg, 3);
  if (!atom->radius_flag)
    in.fail("needs a granular atom style (atom_style granular / sphere) with radius");

  nevery = 1;
  bool h_given = false, thickness_given = false;
  options_.dim = 3;
  options_.slab_normal_axis = 2;
  std::vector<WallSpec> wall_specs;  // the walls so far, for wall_problem()
  while (!in.done()) {
    const std::string kw = in.keyword();
    if (kw == "h") {
      options_.h = in.positive("h");
      h_given = true;
    } else if (kw == "kernel") {
      options_.kernel = in.word("kernel");  // checked by the estimator below
    } else if (kw == "every") {
      nevery = static_cast<int>(in.positive_integer("every"));  // range of int: checked
    } else if (kw == "dim") {
      // Any long, so that e.g. 2^32 + 2 is refused by the 2-or-3 test below, not wrapped to 2.
      const long d = in.integer("dim", std::numeric_limits<long>::min(), std::numeric_limits<long>::max());
      if (d != 2 && d != 3) in.fail("keyword 'dim' must be 2 (quasi-2D slab) or 3, got " + std::to_string(d));
      options_.dim = static_cast<int>(d);
    } else if (kw == "normal") {
      const std::string w = in.word("normal");
      if (axis_of(w) < 0) in.fail("keyword 'normal' expects x, y or z, got '" + w + "'");
      options_.slab_normal_axis = axis_of(w);
    } else if (kw == "thickness") {
      options_.slab_thickness = in.positive("thickness");
      thickness_given = true;
    } else if (kw == "lambda") {
      const std::string w = in.word("lambda");
      if (w == "calibrate") {
        calibrate_ = true;
      } else {
        double value = 0.0;
        if (!to_double(w.c_str(), value)) {
          char* end = nullptr;
          std::strtod(w.c_str(), &end);  // parses whole: nan, inf, 1e999 (not finite)
          in.fail("keyword 'lambda' expects 'calibrate' or a " +
                  std::string(*end == '\0' ? "finite " : "") + "number, got '" + w + "'");
        }
        if (!(value > 0.0)) in.fail("keyword 'lambda' must be positive, got " + w);
        calibrate_ = false;
        lambda_ = value;
        lambda_known_ = true;
      }
    } else if (kw == "fill") {
      fill_ = in.positive("fill");
      if (fill_ > 1.0) in.fail("keyword 'fill' (filling ratio) must be in (0, 1], got " + number_text(fill_, 10));
    } else if (kw == "floor") {
      options_.porosity_floor = in.non_negative("floor");
      if (options_.porosity_floor >= 1.0)
        in.fail("keyword 'floor' must be below 1, got " + number_text(options_.porosity_floor, 10));
    } else if (kw == "wall") {
      const WallSpec spec =
          read_wall(in, /*allow_mesh=*/false, wall_specs, domain->boxlo, domain->boxhi);
      PendingWall w{};
      w.kind = spec.kind == "zcylinder" ? 'c' : spec.kind[0];
      w.position = spec.position;
      w.cx = spec.cx;
      w.cy = spec.cy;
      walls_.push_back(w);
    } else {
      in.fail("unknown keyword '" + kw +
              "' (known: h, kernel, every, dim, normal, thickness, lambda, fill, floor, wall)");
    }
  }
  if (!h_given) in.fail("keyword 'h' (smoothing length, e.g. 2.5 particle diameters) is required");
  if (options_.dim == 2 && !thickness_given)
    in.fail("keyword 'thickness' (slab thickness, e.g. one particle diameter) is required with dim 2");
  if (options_.dim == 3 && thickness_given)
    in.fail("keyword 'thickness' only applies to dim 2");
  if (!calibrate_ && fill_ > 0.0) in.fail("keyword 'fill' only applies to 'lambda calibrate'");
  for (const PendingWall& w : walls_)
    if (options_.dim == 2 && w.kind != 'c' && w.kind - 'x' == options_.slab_normal_axis)
      in.fail("keyword 'wall': a plane normal to the slab normal makes no sense with dim 2");
  try {
    estimator_ = std::make_unique<KernelPorosityEstimator>(options_);  // validates h, floor, ...
  } catch (const pcdd::InvalidArgument& e) {
    in.fail("keyword '" + keyword_of(e.argument()) + "': " + e.what());
  }

  peratom_flag = 1;
  size_peratom_cols = 0;
  // f_ID is defined at every step: the values of the last evaluation step (see setmask). A
  // dump or variable at another step gets those; fix coupling/pcdd reads them in post_force.
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;  // lambda and the clamp counts are defined at every step
  extvector = 0;
  create_attribute = 1;
  restart_global = 1;   // λ, counters, last evaluation step (write_restart, restart)
  restart_peratom = 1;  // ε_i per atom (pack_restart, unpack_restart)

  grow_arrays(atom->nmax);
  atom->add_callback(0);  // grow / copy / exchange
  atom->add_callback(1);  // per-atom restart
  for (int i = 0; i < atom->nlocal; ++i) porosity_[i] = 1.0;
  // LIGGGHTS' Modify::setup calls set_arrays for every atom at the first setup of a fix with
  // create_attribute that was "just created" — after setup_pre_force, where this fix evaluates,
  // so it would reset the fresh values to 1. Every atom already has 1 from above, and atoms
  // created later get set_arrays from the fix that creates them.
  just_created = 0;
}

FixPorosityKernel::~FixPorosityKernel() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(porosity_);
}

// pre_force, not end_of_step: on an evaluation step the values are ready before post_force,
// where fix coupling/pcdd sends the particle state of a coupling step (no one-step lag), and
// the positions are already those of the step (initial_integrate and ghost update are done).
// PRE_EXCHANGE, PRE_NEIGHBOR: the count of lost particles around LIGGGHTS' exchange.
int FixPorosityKernel::setmask() { return PRE_FORCE | PRE_EXCHANGE | PRE_NEIGHBOR; }

void FixPorosityKernel::setup_pre_exchange() { lost_.start_run(lmp); }
void FixPorosityKernel::pre_exchange() { lost_.before_exchange(lmp); }
void FixPorosityKernel::setup_pre_neighbor() { lost_.after_exchange(lmp, *this); }
void FixPorosityKernel::pre_neighbor() { lost_.after_exchange(lmp, *this); }

namespace {
// Layout of the global restart record (doubles). Bump kRestartFormat when it changes.
// Format 4: format 3's doubles and the kernel (kernel_code) in a checked record of version 4.
// Format 3: format 2's doubles inside a checked record (restart_record.hpp: magic, version 3,
// size, checksum), per-atom records {3, ε_i, check}; still read (kernel: quintic, the only
// one then). Formats 1 (λ only, no per-atom record; ends after kEvaluations) and 2 (the same
// doubles without the record; per-atom {2, ε_i}) of older builds are still read, unchecked.
constexpr double kRestartFormat = 4.0;
constexpr std::uint32_t kRestartRecordVersion = 4;
enum RestartField {
  kFormat, kLambdaKnown, kLambda, kH, kDim, kNormal, kThickness, kClampedTotal, kEvaluations,
  kFormat1Size,
  kValuesCurrent = kFormat1Size, kLastEvalStep, kClampedLast,
  kFormat3Size,
  kKernel = kFormat3Size,
  kRestartSize
};

// The kernel in the restart record: the low 32 bits of the FNV-1a of its name, exact in a
// double, so that adding or reordering kernels keeps older files readable.
double kernel_code(const std::string& name) {
  return static_cast<double>(fnv1a64(name.data(), name.size()) & 0xffffffffu);
}
std::string kernel_of_code(double code) {
  for (std::size_t k = 0; k < pcdd::Kernels::size; ++k)
    if (kernel_code(pcdd::kernel_name(k)) == code) return pcdd::kernel_name(k);
  return "a kernel this build does not know (code " + number_text(code, 10) + ")";
}
}  // namespace

void FixPorosityKernel::write_restart(FILE* fp) {
  double list[kRestartSize];
  list[kFormat] = kRestartFormat;
  list[kLambdaKnown] = lambda_known_ ? 1.0 : 0.0;
  list[kLambda] = lambda_;
  list[kH] = options_.h;
  list[kDim] = options_.dim;
  list[kNormal] = options_.slab_normal_axis;
  list[kThickness] = options_.slab_thickness;
  list[kClampedTotal] = static_cast<double>(clamped_total_);
  list[kEvaluations] = static_cast<double>(evaluations_);
  list[kValuesCurrent] = values_current_ ? 1.0 : 0.0;
  list[kLastEvalStep] = static_cast<double>(last_eval_step_);  // exact below 2^53 steps
  list[kClampedLast] = static_cast<double>(clamped_last_);
  list[kKernel] = kernel_code(options_.kernel);
  if (comm->me == 0) write_restart_record(fp, kRestartRecordVersion, list, sizeof(list));
}

// Called by LIGGGHTS (Modify::add_fix) right after the constructor when the restart file holds
// the state of a fix with this ID and style.
void FixPorosityKernel::restart(char* buf) {
  double list[kRestartSize];
  bool format1 = false;
  list[kKernel] = kernel_code("quintic");  // records before format 4
  if (has_restart_record_header(buf)) {
    try {
      // A record of format 3 is one double shorter; any other size is checked as format 4.
      const bool format3 = restart_record_claimed_size(buf) == sizeof(double) * kFormat3Size;
      const std::size_t size = sizeof(double) * (format3 ? kFormat3Size : kRestartSize);
      std::memcpy(list, open_restart_record(buf, format3 ? 3 : kRestartRecordVersion, size), size);
    } catch (const RestartRecordError& e) {
      fatal(error, "fix porosity/kernel: the restart file's state of fix " + std::string(id) +
                       " is not usable: " + e.what() + "; nothing of it was read");
    }
  } else {
    // An older build's record: plain doubles, format 1 or 2 first.
    std::memcpy(list, buf, sizeof(double));
    format1 = list[kFormat] == 1.0;
    if (list[kFormat] != 2.0 && !format1)
      fatal(error, "fix porosity/kernel: the restart file's state of fix " + std::string(id) +
                       " is not usable: it has neither the checked record of format " +
                       number_text(kRestartFormat, 10) + " (magic \"PCDR\") nor an older "
                       "format 1 or 2 (its first value is " + number_text(list[kFormat], 10) +
                       "): written by another build, or damaged");
    std::memcpy(list, buf, sizeof(double) * (format1 ? kFormat1Size : kRestartSize));
  }
  // λ belongs to the kernel it was calibrated with: refuse to carry it over to another one.
  auto mismatch = [&](const char* keyword, double stored, double now) {
    fatal(error, std::string("fix porosity/kernel: keyword '") + keyword + "' is " + number_text(now, 10) +
                     " but fix " + id + " in the restart file had " + number_text(stored, 10) +
                     "; its lambda belongs to that kernel: use the same settings, or another fix "
                     "ID to calibrate anew");
  };
  if (list[kKernel] != kernel_code(options_.kernel))
    fatal(error, "fix porosity/kernel: keyword 'kernel' is " + options_.kernel + " but fix " + id +
                     " in the restart file had " + kernel_of_code(list[kKernel]) +
                     "; its lambda belongs to that kernel: use the same settings, or another fix "
                     "ID to calibrate anew");
  if (std::abs(list[kH] - options_.h) > 1e-12 * options_.h) mismatch("h", list[kH], options_.h);
  if (list[kDim] != options_.dim) mismatch("dim", list[kDim], options_.dim);
  if (options_.dim == 2) {
    if (list[kNormal] != options_.slab_normal_axis)
      mismatch("normal", list[kNormal], options_.slab_normal_axis);
    if (std::abs(list[kThickness] - options_.slab_thickness) > 1e-12 * options_.slab_thickness)
      mismatch("thickness", list[kThickness], options_.slab_thickness);
  }
  clamped_total_ = static_cast<long>(list[kClampedTotal]);
  evaluations_ = static_cast<long>(list[kEvaluations]);
  if (!format1) {
    // The per-atom ε_i follow (unpack_restart, called by LIGGGHTS right after this).
    values_current_ = list[kValuesCurrent] != 0.0;
    last_eval_step_ = static_cast<long>(list[kLastEvalStep]);
    clamped_last_ = static_cast<long>(list[kClampedLast]);
  }
  std::string line;
  if (list[kLambdaKnown] == 0.0) {
    line = "fix porosity/kernel: the restart file holds no lambda for fix " + std::string(id) +
           " (never evaluated): lambda as set by this command\n";
  } else if (!calibrate_) {
    line = "fix porosity/kernel: lambda " + number_text(lambda_, 10) + " given explicitly; the restart file's " +
           number_text(list[kLambda], 10) + " is not used\n";
  } else {
    lambda_ = list[kLambda];
    lambda_known_ = true;
    line = "fix porosity/kernel: lambda = " + number_text(lambda_, 10) +
           " restored from the restart file (not recalibrated)\n";
  }
  if (comm->me == 0) {
    if (screen) std::fputs(line.c_str(), screen);
    if (logfile) std::fputs(line.c_str(), logfile);
  }
}

double FixPorosityKernel::extend_cut_ghost() {
  // LIGGGHTS' granular communication acquires ghosts within cut/2 + skin/2 of a sub-domain,
  // where cut = max(neighbour cut-off, this + skin). Returning twice the kernel's support (6h
  // for the quintic) gives ghosts out to the support + skin: the kernel support plus the
  // largest relative motion between two neighbour builds.
  // Where no direction has ghosts (one process, no periodic direction) nothing is asked: the
  // cut-off also sizes the neighbour bins' ghost margin, and 6h around a thin slab would make
  // stock LIGGGHTS clear tens of times more bins at every neighbour build (measured,
  // bench/liggghts/README.md).
  if (!ghosts_needed()) return 0.0;
  return 2.0 * estimator_->support();
}

// "3h (quintic)": the support in units of h, for messages.
std::string FixPorosityKernel::support_text() const {
  return number_text(estimator_->support() / options_.h, 4) + "h (" + options_.kernel + ")";
}

bool FixPorosityKernel::ghosts_needed() const {
  for (int d = 0; d < 3; ++d)
    if (comm->procgrid[d] > 1 || domain->periodicity[d]) return true;
  return false;
}

void FixPorosityKernel::init() {
  // Positions read from a damaged restart or data file stop here, before LIGGGHTS bins them.
  require_finite_positions(lmp, *this, "at the start of a run");
  lost_.init(lmp, *this);
  if (domain->triclinic) fatal(error, "fix porosity/kernel: triclinic boxes are not supported");
  if (options_.dim == 2 && domain->periodicity[options_.slab_normal_axis])
    fatal(error, "fix porosity/kernel: with dim 2 the box must not be periodic along the slab "
                      "normal (keyword 'normal'), or periodic images would be counted in the slab");
  // Mirror walls: the particle side is the side of the box centre.
  PorosityOptions options = options_;
  options.planes.clear();
  options.cylinders.clear();
  for (const PendingWall& w : walls_) {
    if (w.kind == 'c') {
      options.cylinders.push_back(
          CylinderWall{::pcdd::Vec3(w.cx, w.cy, 0.0), ::pcdd::Vec3(0.0, 0.0, 1.0), w.position});
      continue;
    }
    const int axis = w.kind - 'x';
    const double centre = 0.5 * (domain->boxlo[axis] + domain->boxhi[axis]);
    ::pcdd::Vec3 point = ::pcdd::Vec3::Zero(), normal = ::pcdd::Vec3::Zero();
    point[axis] = w.position;
    normal[axis] = centre >= w.position ? 1.0 : -1.0;
    options.planes.push_back(PlaneWall{point, normal});
  }
  try {
    estimator_ = std::make_unique<KernelPorosityEstimator>(options);
  } catch (const pcdd::InvalidArgument& e) {
    fatal(error, "fix porosity/kernel: keyword 'wall': " + std::string(e.what()));
  }
}

void FixPorosityKernel::check_ghost_cutoff() const {
  const double needed = estimator_->support() + neighbor->skin;
  for (int d = 0; d < 3; ++d) {
    if (options_.dim == 2 && d == options_.slab_normal_axis) continue;
    if (comm->procgrid[d] == 1 && !domain->periodicity[d]) continue;  // no ghosts needed
    const double width = atom->radius ? 0.5 * comm->cutghost[d] + 0.5 * neighbor->skin
                                      : comm->cutghost[d];
    if (width < needed * (1.0 - 1e-12))
      fatal(error, "fix porosity/kernel: ghost atoms reach " + number_text(width, 10) +
                         " but the kernel support " + support_text() + " plus the skin needs " +
                         number_text(needed, 10) +
                         "; set 'communicate single cutoff " + number_text(2.0 * needed - neighbor->skin, 10) + "'");
  }
}

// Before the forces of a run's setup (and so before every fix's setup, where fix
// coupling/pcdd opens its first coupling step). Evaluates on an evaluation step — as the
// uninterrupted run's pre_force did at this step: after read_restart in serial the atoms are in
// the file's order, which is that run's order, so the values are bitwise its values — and when
// there are no values yet (first run; a restart file without per-atom values). Otherwise the
// values of the last evaluation step (restored from the restart file, or kept from the previous
// run) stay, as in a run that had not stopped.
void FixPorosityKernel::setup_pre_force(int) {
  check_ghost_cutoff();
  if (update->ntimestep % nevery == 0 || !values_current_) evaluate();
}

void FixPorosityKernel::pre_force(int) {
  if (update->ntimestep % nevery == 0) evaluate();
}

double FixPorosityKernel::filling_ratio_from_box() const {
  double solid = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) {
      const double d = 2.0 * atom->radius[i];
      solid += kPi * d * d * d / 6.0;
    }
  double total = 0.0;
  MPI_Allreduce(&solid, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  double volume = 1.0;
  for (int d = 0; d < 3; ++d)
    volume *= (options_.dim == 2 && d == options_.slab_normal_axis) ? options_.slab_thickness
                                                                   : domain->prd[d];
  return total / volume;
}

void FixPorosityKernel::evaluate() {
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  double** x = atom->x;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  // The estimator refuses non-finite coordinates by throwing, which LIGGGHTS does not catch
  // (std::terminate); name the particle instead, on every process (collective: a process
  // may hold the bad particle only as a ghost, and its estimator would throw too).
  require_finite_positions(lmp, *this, "in the kernel porosity");

  // Group all (every atom, LIGGGHTS' group 0): the estimator reads LIGGGHTS' own arrays in
  // place — positions (one block of nmax × 3), radii — locals first, then ghosts, as it
  // wants them. No copy.
  if (igroup == 0) {
    const std::size_t n_local = static_cast<std::size_t>(nlocal);
    try {
      estimator_->solid_sums_from_radii(nall > 0 ? x[0] : nullptr, radius, n_local,
                                        static_cast<std::size_t>(nall), sums_);
    } catch (const pcdd::InvalidArgument& e) {
      // Not expected after the check above; still an ERROR rather than std::terminate.
      fatal_one(lmp, "fix porosity/kernel: " + std::string(e.what()));
    }
    store_porosity(n_local, false);
    return;
  }
  // Another group: gathered. Written through raw pointers into buffers sized for every atom
  // (capacity kept between evaluations), then cut to the group: no per-value push_back.
  xyz_.resize(3 * static_cast<std::size_t>(nall));
  diameters_.resize(static_cast<std::size_t>(nall));
  local_index_.resize(static_cast<std::size_t>(nlocal));
  double* xyz = xyz_.data();
  double* diameter = diameters_.data();
  std::size_t n_total = 0, n_eval = 0;
  for (int pass = 0; pass < 2; ++pass) {  // local particles first, then ghosts that contribute
    const int begin = pass == 0 ? 0 : nlocal, end = pass == 0 ? nlocal : nall;
    for (int i = begin; i < end; ++i) {
      if (!(mask[i] & groupbit)) continue;
      xyz[3 * n_total] = x[i][0];
      xyz[3 * n_total + 1] = x[i][1];
      xyz[3 * n_total + 2] = x[i][2];
      diameter[n_total++] = 2.0 * radius[i];
      if (pass == 0) local_index_[n_eval++] = i;
    }
  }
  xyz_.resize(3 * n_total);
  diameters_.resize(n_total);
  local_index_.resize(n_eval);
  try {
    estimator_->solid_sums(xyz_.data(), diameters_.data(), n_eval, n_total, sums_);
  } catch (const pcdd::InvalidArgument& e) {
    fatal_one(lmp, "fix porosity/kernel: " + std::string(e.what()));
  }
  store_porosity(n_eval, true);
}

// λ (calibrated on the first evaluation with particles), then ε_i from sums_ of the
// evaluated atoms: local_index_[0 .. n_eval) if `gathered`, else atoms 0 .. n_eval − 1.
void FixPorosityKernel::store_porosity(std::size_t n_eval, bool gathered) {
  if (!lambda_known_) {
    double local[2] = {0.0, static_cast<double>(n_eval)}, global[2];
    for (double s : sums_) local[0] += s;
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
    if (global[1] == 0.0) {  // no particles yet (e.g. before insertion): try again later
      values_current_ = true;  // all 1, as set_arrays leaves them
      return;
    }
    const double fill = fill_ > 0.0 ? fill_ : filling_ratio_from_box();
    try {
      lambda_ = pcdd::calibrate_lambda(global[0], static_cast<std::size_t>(global[1]), fill);
    } catch (const pcdd::InvalidArgument& e) {
      fatal(error, "fix porosity/kernel: lambda calibration failed (keyword 'fill'): " +
                         std::string(e.what()));
    }
    lambda_known_ = true;
    if (comm->me == 0) {
      const std::string line = "fix porosity/kernel: lambda = " + number_text(lambda_, 10) +
                               " calibrated on " + number_text(global[1], 10) + " particles, filling ratio " +
                               number_text(fill, 10) + (fill_ > 0.0 ? " (keyword 'fill')\n" : " (from the box)\n");
      if (screen) std::fputs(line.c_str(), screen);
      if (logfile) std::fputs(line.c_str(), logfile);
    }
  }

  if (!ranges_checked_) warn_if_out_of_range();
  estimator_->porosity_from_sums(sums_, lambda_, result_);
  if (gathered) {
    for (std::size_t k = 0; k < n_eval; ++k) porosity_[local_index_[k]] = result_.porosity[k];
  } else {
    std::copy(result_.porosity.begin(), result_.porosity.begin() + n_eval, porosity_);
  }
  long local_clamped = static_cast<long>(result_.clamped), clamped = 0;
  MPI_Allreduce(&local_clamped, &clamped, 1, MPI_LONG, MPI_SUM, world);
  values_current_ = true;
  // A second evaluation at the same step (the setup of a run that starts where the previous
  // run, or the run that wrote the restart file, ended on an evaluation step) replaces the
  // first in the counts, so they are those of a run that had not stopped.
  const long step = static_cast<long>(update->ntimestep);
  if (step == last_eval_step_) {
    clamped_total_ -= clamped_last_;
  } else {
    ++evaluations_;
    last_eval_step_ = step;
  }
  clamped_last_ = clamped;
  clamped_total_ += clamped;
  if (clamped > 0 && !warned_clamp_ && comm->me == 0) {
    warned_clamp_ = true;
    error->warning(FLERR, ("fix porosity/kernel: " + std::to_string(clamped) +
                           " particle(s) raised to the porosity floor " +
                           number_text(options_.porosity_floor, 10) + " at step " +
                           std::to_string(static_cast<long>(update->ntimestep)) +
                           " (counted in f_ID[2], f_ID[3] and at the end of the run)")
                              .c_str());
  }
}

// Collective. Once there are particles in the group (λ is known by then: calibrated, given, or
// restored): a WARNING for each of h and λ outside its sensible range (kHMinDiameters ...).
void FixPorosityKernel::warn_if_out_of_range() {
  double local[2] = {0.0, 0.0}, global[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) {
      local[0] += 2.0 * atom->radius[i];
      local[1] += 1.0;
    }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  if (global[1] == 0.0) return;
  ranges_checked_ = true;
  if (comm->me != 0) return;
  const double d_mean = global[0] / global[1];
  const double h_in_d = options_.h / d_mean;
  if (!(h_in_d >= kHMinDiameters && h_in_d <= kHMaxDiameters))
    error->warning(FLERR, ("fix porosity/kernel: keyword 'h' = " + number_text(options_.h, 10) + " is " +
                           number_text(h_in_d, 10) + " mean particle diameters (" + number_text(d_mean, 10) + " over " +
                           number_text(global[1], 10) + " particles of the group), outside the sensible "
                           "range " + number_text(kHMinDiameters, 10) + " to " + number_text(kHMaxDiameters, 10) +
                           " diameters (usual: 2.5): " +
                           (h_in_d < kHMinDiameters
                                ? "the kernel support " + support_text() + " reaches only touching neighbours"
                                : "the kernel averages over clusters and costs (support/d)^dim "
                                  "neighbours per particle") +
                           "; check its units")
                              .c_str());
  if (!(lambda_ >= kLambdaMin && lambda_ <= kLambdaMax))  // also a NaN from a damaged restart
    error->warning(FLERR, ("fix porosity/kernel: lambda = " + number_text(lambda_, 10) + " (" +
                           (!calibrate_ ? "keyword 'lambda'" : "calibrated or restored") +
                           ") is outside the sensible range " + number_text(kLambdaMin, 10) + " to " +
                           number_text(kLambdaMax, 10) +
                           ": lambda is about 1 where the particles fill their box; far from 1 "
                           "the kernel sums and the filling ratio do not describe the same bed "
                           "(units of h or thickness, a box much larger than the bed, keyword "
                           "'fill')")
                              .c_str());
}

void FixPorosityKernel::post_run() {
  lost_.end_run(lmp, *this);
  if (comm->me != 0) return;
  const std::string line = "fix porosity/kernel: " + std::to_string(evaluations_) +
                           " evaluations, lambda = " + number_text(lambda_, 10) + ", " +
                           std::to_string(clamped_total_) + " clamps to the floor " +
                           number_text(options_.porosity_floor, 10) + " in total\n";
  if (screen) std::fputs(line.c_str(), screen);
  if (logfile) std::fputs(line.c_str(), logfile);
}

double FixPorosityKernel::compute_vector(int i) {
  if (i == 0) return lambda_;
  if (i == 1) return static_cast<double>(clamped_last_);
  return static_cast<double>(clamped_total_);
}

void FixPorosityKernel::grow_arrays(int nmax) {
  memory->grow(porosity_, nmax > 0 ? nmax : 1, "porosity/kernel:porosity");
  vector_atom = porosity_;
}

void FixPorosityKernel::copy_arrays(int i, int j, int) { porosity_[j] = porosity_[i]; }

void FixPorosityKernel::set_arrays(int i) { porosity_[i] = 1.0; }

int FixPorosityKernel::pack_exchange(int i, double* buf) {
  buf[0] = porosity_[i];
  return 1;
}

int FixPorosityKernel::unpack_exchange(int nlocal, double* buf) {
  porosity_[nlocal] = buf[0];
  return 1;
}

// Per-atom restart record: {length 3, ε_i, check} (LIGGGHTS' convention: the first value is the
// length of the fix's record, so the records of several fixes can be skipped in atom->extra;
// check = per_atom_check(tag, ε_i), restart_record.hpp). Older builds wrote {2, ε_i}.
int FixPorosityKernel::pack_restart(int i, double* buf) {
  buf[0] = 3.0;
  buf[1] = porosity_[i];
  buf[2] = per_atom_check(atom->tag[i], &buf[1], 1);
  return 3;
}

void FixPorosityKernel::unpack_restart(int nlocal, int nth) {
  const double* extra = atom->extra[nlocal];
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[m]);
  const double length = extra[m];
  const std::string where = "fix porosity/kernel: the restart file's per-atom value of fix " +
                            std::string(id) + " for atom " + std::to_string(atom->tag[nlocal]);
  if (length == 3.0) {
    const double check = per_atom_check(atom->tag[nlocal], &extra[m + 1], 1);
    if (extra[m + 2] != check)
      fatal_one(lmp, where + " (epsilon_i = " + number_text(extra[m + 1], 17) + ") fails its check (" +
                         number_text(extra[m + 2], 10) + " stored, " + number_text(check, 10) +
                         " computed): the file is damaged; nothing of it is used");
  } else if (length != 2.0) {
    fatal_one(lmp, where + " is not usable: its record has length " + number_text(length, 10) +
                       ", expected 3 (or 2 from an older build): the file is damaged");
  }
  porosity_[nlocal] = extra[m + 1];
}

int FixPorosityKernel::size_restart(int) { return 3; }

int FixPorosityKernel::maxsize_restart() { return 3; }

double FixPorosityKernel::memory_usage() {
  return sizeof(double) * (atom->nmax + xyz_.capacity() + diameters_.capacity() + sums_.capacity());
}

}  // namespace pcdd::liggghts
