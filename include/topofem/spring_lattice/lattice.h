#pragma once
// The spring lattice: reference node positions with their surface frame, the
// triangles of each layer, and the springs with stiffness and rest length.
//
// Nodes of a thick sheet come in pairs: node i of the bottom (basal) layer and
// node i + n_surface of the top (apical) layer lie on the same normal of the
// reference mid-surface. A thin sheet has a single layer (layer 0).
#include <deal.II/base/tensor.h>

#include <array>
#include <string>
#include <vector>

namespace topofem::spring_lattice
{
  using Vec3 = dealii::Tensor<1, 3, double>;

  enum class SpringType
  {
    in_plane = 0, // an edge of the triangulation of one layer
    vertical = 1, // joins the two nodes on one normal (through the thickness)
    diagonal = 2  // joins a node of one layer to an in-plane neighbour's partner
  };

  const char *
  spring_type_name(SpringType type);

  struct Spring
  {
    unsigned int i, j;
    SpringType   type;
    double       stiffness;
    double       rest_length;
  };

  // One reference surface sampled by nodes and triangulated; what lattice
  // sources produce before the sheet is given its thickness.
  struct SampledSurface
  {
    std::vector<Vec3>                        points;
    std::vector<Vec3>                        normals;   // unit normal of the reference surface
    std::vector<double>                      arc_length; // geodesic distance from the centre/pole
    std::vector<std::array<unsigned int, 3>> triangles; // consistently oriented with the normals
    Vec3 axis{{0., 0., 1.}};   // symmetry axis through `centre`: defines r, theta and the radial director
    Vec3 centre{{0., 0., 0.}};
  };

  struct Lattice
  {
    std::vector<Vec3>         reference; // reference positions of all nodes
    std::vector<Vec3>         normal;    // t: the normal of the reference mid-surface at each node
    std::vector<double>       arc_length;
    std::vector<unsigned int> layer;     // 0 bottom (basal) or thin sheet, 1 top (apical)
    std::vector<Spring>       springs;

    // Triangles of the reference mid-surface, indexing nodes 0..n_surface-1
    // (the bottom layer); the top layer uses the same triangles shifted by n_surface.
    std::vector<std::array<unsigned int, 3>> triangles;
    unsigned int                             n_surface = 0;
    unsigned int                             n_layers  = 1;
    double                                   thickness = 0.;
    Vec3                                     axis{{0., 0., 1.}};
    Vec3                                     centre{{0., 0., 0.}};
    // true if the springs already carry their rest lengths (imported lattices)
    bool has_rest_lengths = false;

    unsigned int
    n_nodes() const
    {
      return reference.size();
    }
  };

  struct SpringStiffness
  {
    double in_plane = 1., vertical = 1., diagonal = 1.;
    double
    of(SpringType type) const
    {
      return type == SpringType::in_plane ? in_plane :
             type == SpringType::vertical ? vertical :
                                            diagonal;
    }
  };

  // Builds a lattice from one reference surface: a thin sheet (n_layers = 1)
  // or a thick one whose layers are offset by -/+ thickness/2 along the normal,
  // joined by vertical springs and, if `diagonals`, by two diagonal springs per
  // in-plane edge. Rest lengths are set to the reference lengths.
  Lattice
  make_lattice(const SampledSurface &surface,
               unsigned int          n_layers,
               double                thickness,
               bool                  diagonals,
               const SpringStiffness &stiffness);

  // Mid-surface positions of a (relaxed) configuration: the mean of each node
  // pair of a thick sheet, the nodes themselves for a thin one.
  std::vector<Vec3>
  mid_surface(const Lattice &lattice, const std::vector<Vec3> &positions);

  // Current lengths of all springs.
  std::vector<double>
  spring_lengths(const Lattice &lattice, const std::vector<Vec3> &positions);
} // namespace topofem::spring_lattice
