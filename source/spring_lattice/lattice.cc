#include <topofem/spring_lattice/lattice.h>

#include <algorithm>
#include <stdexcept>

namespace topofem::spring_lattice
{
  const char *
  spring_type_name(SpringType type)
  {
    switch (type)
      {
        case SpringType::in_plane:
          return "in-plane";
        case SpringType::vertical:
          return "vertical";
        default:
          return "diagonal";
      }
  }

  namespace
  {
    // The unique edges of a triangulation, each as (smaller, larger) index.
    std::vector<std::pair<unsigned int, unsigned int>>
    unique_edges(const std::vector<std::array<unsigned int, 3>> &triangles)
    {
      std::vector<std::pair<unsigned int, unsigned int>> edges;
      edges.reserve(3 * triangles.size());
      for (const auto &t : triangles)
        for (unsigned int e = 0; e < 3; ++e)
          {
            const unsigned int a = t[e], b = t[(e + 1) % 3];
            edges.emplace_back(std::min(a, b), std::max(a, b));
          }
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      return edges;
    }
  } // namespace

  Lattice
  make_lattice(const SampledSurface  &surface,
               const unsigned int     n_layers,
               const double           thickness,
               const bool             diagonals,
               const SpringStiffness &stiffness)
  {
    if (n_layers != 1 && n_layers != 2)
      throw std::invalid_argument("a lattice has one or two layers");
    const unsigned int n = surface.points.size();
    if (surface.normals.size() != n || surface.arc_length.size() != n)
      throw std::invalid_argument("sampled surface: one normal and arc length per point needed");

    Lattice lattice;
    lattice.n_surface = n;
    lattice.n_layers  = n_layers;
    lattice.thickness = n_layers == 2 ? thickness : 0.;
    lattice.triangles = surface.triangles;
    lattice.axis      = surface.axis;
    lattice.centre    = surface.centre;
    for (unsigned int l = 0; l < n_layers; ++l)
      {
        const double offset = n_layers == 2 ? (l == 0 ? -0.5 : 0.5) * thickness : 0.;
        for (unsigned int i = 0; i < n; ++i)
          {
            lattice.reference.push_back(surface.points[i] + offset * surface.normals[i]);
            lattice.normal.push_back(surface.normals[i]);
            lattice.arc_length.push_back(surface.arc_length[i]);
            lattice.layer.push_back(l);
          }
      }

    const auto add = [&](unsigned int i, unsigned int j, SpringType type) {
      lattice.springs.push_back(
        {i, j, type, stiffness.of(type), (lattice.reference[j] - lattice.reference[i]).norm()});
    };
    const auto edges = unique_edges(surface.triangles);
    for (unsigned int l = 0; l < n_layers; ++l)
      for (const auto &[a, b] : edges)
        add(a + l * n, b + l * n, SpringType::in_plane);
    if (n_layers == 2)
      {
        for (unsigned int i = 0; i < n; ++i)
          add(i, i + n, SpringType::vertical);
        if (diagonals)
          for (const auto &[a, b] : edges)
            {
              add(a, b + n, SpringType::diagonal);
              add(b, a + n, SpringType::diagonal);
            }
      }
    return lattice;
  }

  std::vector<Vec3>
  mid_surface(const Lattice &lattice, const std::vector<Vec3> &positions)
  {
    const unsigned int n = lattice.n_surface;
    std::vector<Vec3>  mid(positions.begin(), positions.begin() + n);
    if (lattice.n_layers == 2)
      for (unsigned int i = 0; i < n; ++i)
        mid[i] = 0.5 * (positions[i] + positions[i + n]);
    return mid;
  }

  std::vector<double>
  spring_lengths(const Lattice &lattice, const std::vector<Vec3> &positions)
  {
    std::vector<double> l(lattice.springs.size());
    for (std::size_t s = 0; s < l.size(); ++s)
      l[s] = (positions[lattice.springs[s].j] - positions[lattice.springs[s].i]).norm();
    return l;
  }
} // namespace topofem::spring_lattice
