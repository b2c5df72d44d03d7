#pragma once
// Nearest point of a triangle to a point (Ericson, "Real-Time Collision Detection", §5.1.5:
// Voronoi regions of the vertices, edges and face). Used for the van der Waals force between a
// particle and a triangulated (mesh) wall: the gap is the distance from the particle centre to
// the nearest point of the wall minus the radius, and the force points towards that point.
// Degenerate triangles (zero area) are handled as their edges.
#include <array>

namespace pcdd {

using Point3 = std::array<double, 3>;

Point3 closest_point_on_triangle(const Point3& p, const Point3& a, const Point3& b,
                                 const Point3& c);

}  // namespace pcdd
