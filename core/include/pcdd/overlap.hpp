#pragma once
// Overlap geometry for the quasi-2D cell porosity and drag deposition (doc/design.md §1.4).
#include <cstddef>

namespace pcdd {

// Exact area of the disc (centre cx, cy; radius r > 0) inside the axis-aligned rectangle
// [xmin, xmax] × [ymin, ymax]. Summed over any tiling it gives π r².
double disc_rectangle_overlap_area(double cx, double cy, double r, double xmin, double xmax,
                                   double ymin, double ymax);

// The areas of one disc with several rectangles (the cells one particle overlaps), each the
// same number, to the bit, as disc_rectangle_overlap_area gives for that rectangle. Faster for
// a run of neighbouring rectangles: the disc is checked once, and the half-plane and quadrant
// terms that neighbours share (their common face or corner, equal coordinates to the bit) are
// computed once instead of once per rectangle (a disc across one face of a 250 µm cell: 1 asin
// instead of 2; across a corner: 9 quadrant terms instead of 16).
class DiscOverlap {
 public:
  // Throws InvalidArgument naming cx, cy or r as disc_rectangle_overlap_area does.
  DiscOverlap(double cx, double cy, double r);
  // Area of the disc inside [xmin, xmax] × [ymin, ymax]; throws naming a bad bound.
  double area(double xmin, double xmax, double ymin, double ymax);

  // The formula's terms for this disc (relative coordinates): the area left of the line x = a
  // (or below y = a), and that of the quadrant {x < a, y < b}.
  double half(double a);
  double quadrant(double a, double b);

 private:
  double cx_, cy_, r_;
  // Terms computed so far for this disc (a rectangle's own lines and corners); full caches
  // just stop remembering.
  struct Half { double a, value; };
  struct Quadrant { double a, b, value; };
  Half half_[8];
  Quadrant quadrant_[16];
  int n_half_ = 0, n_quadrant_ = 0;
};

// The half-plane term DiscOverlap::half for many discs at once: area[k] = the area of the disc
// of radius r[k] on the side x < a[k] of a line, a[k] relative to the disc's centre (0 for
// a[k] <= −r[k], π r[k]² for a[k] >= r[k]). The same formula as DiscOverlap::half, on vector
// lanes (Highway's Asin and Sqrt instead of glibc's asin and sqrt: within a few ulps of π r²
// of it). pcddFoam's quasi-2D weights of the particles that cross one cell face: the area on
// the face's one side is area[k], on the other π r² − area[k] (one asin per particle, 8 at a
// time on AVX-512). r[k] > 0 and a[k] finite (not checked: the callers' cell boxes are).
void disc_half_plane_areas(std::size_t n, const double* a, const double* r, double* area);

// A 2D area porosity to a 3D-equivalent one: ε_3D = 1 − 2/sqrt(π √3) · (1 − ε_2D)^(3/2).
double porosity_2d_to_3d(double eps_2d);

}  // namespace pcdd
