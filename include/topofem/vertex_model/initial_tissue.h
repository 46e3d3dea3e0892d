#pragma once
// Sources of the initial tissue. All throw std::runtime_error with a message
// fit for the user (the model turns it into an InputError naming its entry).

#include <topofem/vertex_model/tissue.h>

#include <filesystem>
#include <string>
#include <vector>

namespace topofem::vertex_model
{
  // TopoSPAM's format: first line the number of cells; then per cell a line with
  // its vertex count n followed by n lines "x y z" (clockwise seen from outside).
  // Junctions closer than merge_tolerance are merged; each cell is oriented
  // counter-clockwise about the outward direction of its centre. The result is
  // checked to be a closed surface with V - E + F = 2. Lines after the
  // announced cells are ignored (as TopoSPAM does) with a warning.
  Tissue
  read_topospam_tissue(const std::filesystem::path &file,
                       double                       merge_tolerance = 1e-10,
                       std::vector<std::string>    *warnings        = nullptr);

  // A polygon surface mesh in any format CGAL reads (OFF, OBJ, PLY, STL, VTP...).
  // With `dual`, the mesh must be a triangulation and its (circumcentre) dual is
  // the tissue: one cell per mesh vertex, one junction per triangle.
  Tissue
  read_mesh_tissue(const std::filesystem::path &file, bool dual);

  enum class PointDistribution
  {
    random,    // uniform on the sphere, seeded
    fibonacci, // golden-angle spiral (deterministic)
    repulsion  // random, then relaxed by a few hundred steps of 1/r^2 repulsion
  };

  // n points on the unit sphere.
  std::vector<Vec3>
  sphere_points(unsigned int n, PointDistribution distribution, unsigned int seed);

  // Spherical Voronoi tissue of points on the unit sphere: CGAL convex_hull_3
  // gives their spherical Delaunay triangulation, and its dual (junctions at the
  // triangles' circumcentres, projected on the sphere) gives the cells.
  Tissue
  voronoi_tissue(const std::vector<Vec3> &points);

  // Dual of a closed triangle mesh: one junction per triangle (at its
  // circumcentre projected on the unit sphere if on_unit_sphere, else at its
  // centroid), one cell per mesh vertex, oriented counter-clockwise.
  Tissue
  dual_of_triangulation(const Mesh &triangulation, bool on_unit_sphere);

  // One flat regular polygon with `sides` sides of length `side` in the
  // plane z = 0, centred at the origin (an open tissue, for single-cell tests).
  Tissue
  regular_polygon_tissue(unsigned int sides, double side);
} // namespace topofem::vertex_model
