#pragma once
// Kernel (SPH-like) estimate of the local porosity at every particle (doc/design.md §1.1):
//   ε_i = 1 − λ Σ_j W(|r_i − r_j|, h) V_j / t,   j = i included, mirrors across walls included.
// O(N) cell-list neighbour search, each pair once, vectorised (AVX-512 / AVX2+FMA chosen at
// run time, portable code otherwise; core/src/porosity_pair_sums.*). Adapters (LIGGGHTS fix, OpenFOAM side) call this; it knows
// neither code. Under MPI an adapter passes its local particles followed by its ghosts; the
// ghosts must cover the kernel's support (support(): 3h for the quintic) beyond the
// sub-domain for the local sums to equal the serial ones.
//
// Walls: each particle (ghosts included) within the support of a wall, on its particle side,
// gets an image; particles outside a wall get none. Walls are applied in the order given
// (planes, then cylinders) and each mirrors the images of the earlier ones too, so a corner of
// two perpendicular planes is exact. In 2D a plane is a line in the slab plane (the normal's
// component along slab_normal_axis is ignored) and a cylinder must have its axis along
// slab_normal_axis (a circular wall). Errors name the entry, e.g. "planes[1].normal".
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pcdd/vec3.hpp"

#include "pcdd/cell_list.hpp"
#include "pcdd/record_buffer.hpp"
#include "pcdd/wall_mirrors.hpp"

namespace pcdd {
namespace detail {
// A row of cells ahead of a point's own row in the pair-once search (core/src/
// porosity_pair_sums.inc): offsets along the two slower grid axes, and the half-width along x
// of the part of the support that can reach that row, enlarged by a rounding margin.
struct ForwardRow {
  long dy, dz;
  double half_width;
};
}  // namespace detail

// Planar wall: the particle side is (x − point)·normal >= 0 (normal need not be unit length).
struct PlaneWall {
  ::pcdd::Vec3 point;
  ::pcdd::Vec3 normal;
};

// Infinite cylindrical wall, particles inside: distance from the axis <= radius.
struct CylinderWall {
  ::pcdd::Vec3 axis_point;
  ::pcdd::Vec3 axis_direction;
  double radius;
};

struct PorosityOptions {
  std::string kernel = "quintic";  // a name of kernel_registry.hpp (known_kernel_names())
  int dim = 3;                   // 2: quasi-2D slab, 3: 3D bed
  int slab_normal_axis = 2;      // dim = 2 only: axis (0,1,2) across the slab; distances ignore it
  double h = 0.0;                // smoothing length [m], > 0 (doc/design.md default 2.5 d_p);
                                 // the same width for every kernel (kernel_wendland.hpp)
  double slab_thickness = 0.0;   // t [m] for dim = 2 (reference case: d_p); 3D uses t = 1
  double porosity_floor = 0.36;  // ε_i clamped to >= floor (random close packing); clamps counted
  std::vector<PlaneWall> planes;        // mirror particles across each
  std::vector<CylinderWall> cylinders;  // mirror particles across each (3D pipes)
};

struct PorosityResult {
  std::vector<double> porosity;  // ε_i of the evaluated particles
  std::size_t clamped = 0;       // how many were raised to porosity_floor
};

// Buffers of one estimator, reused between calls so that calling every few DEM steps does
// not reallocate (capacity only grows).
struct PorosityWorkspace {
  // Records of dim + 1 doubles per point: working-frame coordinates in units of the kernel's
  // length unit s (kernel_traits.hpp; h for the quintic), then
  // V_j / t. The data
  // come first, then the wall images.
  RecordBuffer points;
  CellList cells;  // the grid (the points are binned by the estimator, two sets on one grid)
  // The same points in cell order as blocks x, y, z, V_j / t and the unnormalised sums (the
  // evaluated points), then x, y, z, V_j / t (the others), each block aligned to 64 bytes and
  // padded, so that the neighbours of a row of cells are read as whole aligned vectors.
  std::vector<double> sorted;
  std::vector<detail::ForwardRow> rows;
  std::vector<detail::ForwardRow> full_rows;
  // The evaluated points and the contributing-only ones (ghosts, wall images) are kept apart:
  // their cell starts, the cells near the latter along x, and the input index of each evaluated
  // point.
  std::vector<std::uint32_t> active_start;
  std::vector<std::uint32_t> passive_start;
  std::vector<std::uint32_t> active_index;
  std::vector<std::uint32_t> cell_of;  // of each point, in input order
  std::vector<std::uint8_t> near_passive;
  std::vector<std::uint32_t> dilation;
  // The pair sum's candidate buffer (one cell's neighbourhood) and its partners' indices.
  std::vector<double> candidates;
  std::vector<std::uint32_t> candidate_index;
};

// Instruction sets of the kernel sum. `automatic` (the default) takes the fastest the CPU
// has; the others are for tests and benchmarks. All give the same sums up to rounding.
enum class PorositySimd { automatic, scalar, avx2, avx512 };
const char* porosity_simd_name(PorositySimd simd);

// The working frame and mirror walls are derived from the options once, in the constructor.
// Not thread-safe: one estimator holds one workspace; use one estimator per thread.
class KernelPorosityEstimator {
 public:
  // Validates the options; throws InvalidArgument naming the bad field ("kernel", "h", "dim",
  // "slab_normal_axis", "slab_thickness", "porosity_floor", "planes", "cylinders").
  explicit KernelPorosityEstimator(PorosityOptions options);
  const PorosityOptions& options() const { return options_; }
  // The kernel's support radius [m] (3h for the quintic): the reach of the sum, of the wall
  // mirrors and of the ghosts an adapter must pass.
  double support() const { return support_units_ * scale_; }
  const char* kernel_name() const;

  // S_i = Σ_j W(|r_i − r_j|, h) V_j / t without λ (self term and wall mirrors included).
  // xyz holds 3·n_total doubles (x0,y0,z0,x1,...), diameters n_total values. Particles
  // [0, n_eval) are evaluated; [n_eval, n_total) only contribute (MPI ghosts; they are
  // mirrored across walls like the others). sums → n_eval. In 2D the coordinate along
  // slab_normal_axis is ignored. Throws InvalidArgument naming "n_eval", "xyz" (null or not
  // finite) or "diameters" (null, negative or not finite).
  void solid_sums(const double* xyz, const double* diameters, std::size_t n_eval,
                  std::size_t n_total, std::vector<double>& sums) const;
  // The same with sizes given as radii (a DEM code's own per-atom array, e.g. LIGGGHTS'
  // atom->radius, read in place); bad ones are reported as "radii".
  void solid_sums_from_radii(const double* xyz, const double* radii, std::size_t n_eval,
                             std::size_t n_total, std::vector<double>& sums) const;

  // The same sum by brute force, O(N²) over the same points and images: the reference for
  // tests and benchmarks.
  void solid_sums_brute_force(const double* xyz, const double* diameters, std::size_t n_eval,
                              std::size_t n_total, std::vector<double>& sums) const;

  // The instruction set of the kernel sum: the fastest available unless set; set_instruction_set
  // throws InvalidArgument("instruction_set") when the CPU lacks it.
  static bool instruction_set_available(PorositySimd simd);
  void set_instruction_set(PorositySimd simd);
  PorositySimd instruction_set() const { return simd_; }

  // ε_i = max(1 − λ S_i, porosity_floor), counting clamps. λ > 0.
  PorosityResult porosity_from_sums(const std::vector<double>& sums, double lambda) const;
  // The same into `result`, reusing its storage (for callers that evaluate every few steps).
  void porosity_from_sums(const std::vector<double>& sums, double lambda,
                          PorosityResult& result) const;

  // solid_sums + porosity_from_sums for a serial set (n_eval = n_total = n).
  PorosityResult compute(const double* xyz, const double* diameters, std::size_t n,
                         double lambda) const;

 private:
  // Fills workspace points with the data (in the working frame) and the wall images.
  // `size_to_diameter` is 1 for diameters, 2 for radii (`size_name` in messages).
  void load_points(const double* xyz, const double* sizes, double size_to_diameter,
                   const char* size_name, std::size_t n_total) const;
  // solid_sums and solid_sums_from_radii: load, then the sums.
  void sums_of_sizes(const double* xyz, const double* sizes, double size_to_diameter,
                     const char* size_name, std::size_t n_eval, std::size_t n_total,
                     std::vector<double>& sums) const;

  PorosityOptions options_;
  std::size_t kernel_ = 0;       // index in Kernels (kernel_registry.hpp)
  double scale_ = 0.0;           // the kernel's length unit s [m]; points are in units of s
  double support_units_ = 0.0;   // the support in units of s
  int axes_[3] = {0, 1, 2};  // working-frame axis k is input axis axes_[k] (2D: in-plane axes)
  std::vector<MirrorPlane> mirror_planes_;  // in units of s, as the points
  std::vector<MirrorCylinder> mirror_cylinders_;
  // The one in use; `automatic` only when Highway's best target on this CPU has no name here
  // (NEON, or SSE4 on an x86 without AVX2): it is then that target's code that runs.
  PorositySimd simd_ = PorositySimd::scalar;
  mutable PorosityWorkspace work_;
};

// λ of doc/design.md §1.1: (λ/N) Σ_i S_i = ε_ts  ⇒  λ = ε_ts · N / Σ_i S_i. sum_of_sums and count are
// global totals (an MPI adapter reduces them first). filling_ratio ε_ts in (0, 1].
double calibrate_lambda(double sum_of_sums, std::size_t count, double filling_ratio);

}  // namespace pcdd
