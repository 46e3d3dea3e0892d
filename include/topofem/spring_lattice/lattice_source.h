#pragma once
// Lattice sources: where the reference lattice comes from (a flat disk, a
// spherical cap, a surface file, TopoSPAM's CSV files, ...). Chosen by name in
// `Spring lattice/Lattice/Shape`; each declares its own subsection there.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/registry.h>
#include <topofem/spring_lattice/lattice.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace topofem::spring_lattice
{
  // The parameters common to all generated lattices (`Spring lattice/Lattice`).
  struct LatticeOptions
  {
    double          spacing   = 0.1;  // target node spacing of the surface sampling
    std::string     placement = "triangular"; // "triangular" or "poisson disk"
    unsigned int    seed      = 1;    // seed of the Poisson-disk sampling
    unsigned int    layers    = 2;
    double          thickness = 0.1;
    bool            diagonals = true;
    SpringStiffness stiffness;
  };

  class LatticeSource
  {
  public:
    virtual ~LatticeSource() = default;

    // Reads the source's own subsection; `prm` is inside "Spring lattice/Lattice".
    // Throws InputError (e.g. for a missing file).
    virtual void
    parse_parameters(dealii::ParameterHandler &prm) = 0;

    virtual Lattice
    create(const LatticeOptions &options) const = 0;
  };

  using LatticeSourceRegistry = Registry<LatticeSource>;

  // --- Building blocks shared by the sources (sampling.cc, triangulate.cc) ---

  // Points of a planar region {inside(x, y)} within [x0, x1] x [y0, y1]: a
  // regular triangular lattice or a seeded Poisson-disk sample (Bridson), with
  // the given boundary points added first (interior points keep at least half
  // a spacing away from them).
  std::vector<std::array<double, 2>>
  sample_planar_region(const std::function<bool(double, double)> &inside,
                       const std::array<double, 4>                &box,
                       const std::vector<std::array<double, 2>>   &boundary_points,
                       double                                      spacing,
                       const std::string                          &placement,
                       unsigned int                                seed);

  // Points spaced `spacing` apart along a circle of radius r (centred at 0).
  std::vector<std::array<double, 2>>
  circle_points(double radius, double spacing);

  // Delaunay triangulation (CGAL) of planar points, counter-clockwise; triangles
  // whose centroid fails `keep` are dropped (holes, concave outlines).
  std::vector<std::array<unsigned int, 3>>
  delaunay_triangles(const std::vector<std::array<double, 2>>   &points,
                     const std::function<bool(double, double)> &keep);

  // Triangles of the convex hull (CGAL) of points on a closed convex surface,
  // oriented outward.
  std::vector<std::array<unsigned int, 3>>
  convex_hull_triangles(const std::vector<Vec3> &points);

  // Reads a triangulated surface (OFF, STL, OBJ, PLY via CGAL; gmsh .msh via
  // read_gmsh_surface) into a sampled surface with area-weighted vertex
  // normals. Throws std::runtime_error.
  SampledSurface
  read_surface_file(const std::filesystem::path &file, double scale);

  // The 3-node triangles of a gmsh ASCII mesh (format 2.2 or 4.1).
  SampledSurface
  read_gmsh_surface(const std::filesystem::path &file, double scale);

  // TopoSPAM's lattice (`nodes_initial.csv`, `springs.csv` in `directory`):
  // the springs keep TopoSPAM's rest lengths (column l0) and stiffnesses.
  Lattice
  read_topospam_lattice(const std::filesystem::path &directory);

  // TopoSPAM's relaxed positions (`nodes_final_topospam.csv`) and residual forces.
  std::vector<Vec3>
  read_topospam_final(const std::filesystem::path &directory, std::vector<Vec3> *forces = nullptr);
} // namespace topofem::spring_lattice

#define TOPOFEM_REGISTER_LATTICE_SOURCE(...) \
  TOPOFEM_REGISTER(topofem::spring_lattice::LatticeSourceRegistry, __VA_ARGS__)
