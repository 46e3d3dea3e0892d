#pragma once
// Discrete curvatures of a triangulated surface (Meyer, Desbrun, Schroeder and
// Barr, "Discrete differential-geometry operators for triangulated
// 2-manifolds", 2003): Gaussian curvature by the angle deficit over the mixed
// (Voronoi/barycentric) area, mean curvature from the cotangent Laplacian of
// the position.
#include <topofem/spring_lattice/lattice.h>

#include <vector>

namespace topofem::spring_lattice
{
  struct Curvatures
  {
    std::vector<double> gaussian; // K; at boundary vertices the (meaningless) deficit pi - sum of angles over the area
    std::vector<double> mean;     // H = (k1 + k2)/2, positive when the surface bends away from the normal
                                  // (H = 1/R on a sphere with outward triangles)
    std::vector<double> k1, k2;   // principal curvatures, H +- sqrt(max(H^2 - K, 0))
    std::vector<double> area;     // mixed area of each vertex
    std::vector<Vec3>   normal;   // area-weighted vertex normals (from the triangle orientation)
    std::vector<bool>   boundary; // on a boundary edge
  };

  Curvatures
  compute_curvatures(const std::vector<Vec3> &points, const std::vector<std::array<unsigned int, 3>> &triangles);

  // Vertices at least `hops` edges away from the boundary (interior measurements).
  std::vector<bool>
  interior_vertices(const std::vector<std::array<unsigned int, 3>> &triangles, unsigned int n_points,
                    unsigned int hops);
} // namespace topofem::spring_lattice
