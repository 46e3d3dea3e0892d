// T2 transitions (t2.h) on a cube with one corner cut off by a small
// triangle: removing the triangle gives back the cube (verification.md §C
// topology: V - E + F = 2, >= 3 sides, no inversion): V 10 -> 8, E 15 -> 12,
// F 7 -> 6, the three pentagons next to the triangle become squares, the merged
// junction sits at the triangle's centre, polarities stay with their cells; a
// triangle above the threshold, or next to another triangle, is kept.

#include <topofem/vertex_model/t2.h>

#include "check.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

using namespace topofem::vertex_model;
using namespace vm_test;

namespace
{
  // The convex polyhedron with the given vertices and faces (unordered vertex
  // sets), each face ordered counter-clockwise about its centre direction.
  Tissue
  convex_polyhedron(const std::vector<Vec3> &x, std::vector<std::vector<unsigned int>> faces)
  {
    for (auto &f : faces)
      {
        Vec3 c;
        for (const unsigned int i : f)
          c += x[i];
        c *= 1.0 / f.size();
        const Vec3 n  = normalized(c);
        const Vec3 e1 = normalized(tangential(x[f[0]] - c, n)), e2 = cross(n, e1);
        std::sort(f.begin(), f.end(), [&](unsigned int a, unsigned int b) {
          return std::atan2(dot(x[a] - c, e2), dot(x[a] - c, e1)) < std::atan2(dot(x[b] - c, e2), dot(x[b] - c, e1));
        });
      }
    return Tissue::from_polygons(x, faces);
  }

  // Cube [-1,1]^3 with the corners in `cut` replaced by triangles at distance eps.
  Tissue
  cut_cube(const std::vector<unsigned int> &cut, double eps)
  {
    std::vector<Vec3>                      x;
    std::vector<std::vector<unsigned int>> corner_of(8);
    std::vector<std::vector<unsigned int>> faces;
    for (unsigned int k = 0; k < 8; ++k)
      {
        const Vec3 c{k & 1 ? 1. : -1., k & 2 ? 1. : -1., k & 4 ? 1. : -1.};
        if (std::find(cut.begin(), cut.end(), k) == cut.end())
          {
            corner_of[k] = {static_cast<unsigned int>(x.size())};
            x.push_back(c);
            continue;
          }
        std::vector<unsigned int> triangle;
        for (unsigned int d = 0; d < 3; ++d)
          {
            Vec3 y = c;
            (d == 0 ? y.x : d == 1 ? y.y : y.z) -= eps * (d == 0 ? c.x : d == 1 ? c.y : c.z);
            triangle.push_back(x.size());
            x.push_back(y);
          }
        corner_of[k] = triangle;
        faces.push_back(triangle);
      }
    // The six sides: corners with coordinate d = s; a cut corner contributes
    // its two cut points lying in that side.
    for (unsigned int d = 0; d < 3; ++d)
      for (const double s : {-1., 1.})
        {
          std::vector<unsigned int> f;
          for (unsigned int k = 0; k < 8; ++k)
            if (((k >> d) & 1 ? 1. : -1.) == s)
              for (const unsigned int i : corner_of[k])
                if (std::abs((d == 0 ? x[i].x : d == 1 ? x[i].y : x[i].z) - s) < 1e-12)
                  f.push_back(i);
          faces.push_back(f);
        }
    return convex_polyhedron(x, faces);
  }

  // The axis direction nearest to the cell's vector area.
  Vec3
  plane_normal(const Tissue &t, const Mesh::Face_index f)
  {
    std::vector<Vec3> x;
    for (const auto v : t.mesh.vertices_around_face(t.mesh.halfedge(f)))
      x.push_back(to_vec3(t.mesh.point(v)));
    Vec3 n;
    for (std::size_t i = 0; i < x.size(); ++i)
      n += cross(x[i], x[(i + 1) % x.size()]);
    // The nearest axis direction (the cube's sides; the merged junction tilts
    // the neighbours of the triangle slightly).
    const double a[3] = {std::abs(n.x), std::abs(n.y), std::abs(n.z)};
    const int    k    = a[0] >= a[1] && a[0] >= a[2] ? 0 : (a[1] >= a[2] ? 1 : 2);
    return k == 0 ? Vec3{n.x > 0 ? 1. : -1., 0, 0} : k == 1 ? Vec3{0, n.y > 0 ? 1. : -1., 0} : Vec3{0, 0, n.z > 0 ? 1. : -1.};
  }

  std::vector<unsigned int>
  side_counts(const Tissue &t)
  {
    std::vector<unsigned int> n;
    for (const auto f : t.mesh.faces())
      n.push_back(t.mesh.degree(f));
    std::sort(n.begin(), n.end());
    return n;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(10);
  const double eps = 0.05; // triangle of side eps sqrt(2), area (sqrt(3)/2) eps^2 = 2.2e-3
  {
    Tissue t = cut_cube({7}, eps);
    check("truncated cube is valid", t.check_invariants().empty(), t.check_invariants());
    check("V, E, F = 10, 15, 7", t.n_vertices() == 10 && t.n_bonds() == 15 && t.n_cells() == 7);
    // Polarity: label each cell by the cube side it lies on (the triangle by
    // the nearest axis too; it is removed), to follow it.
    std::vector<Vec3> p;
    for (const auto f : t.mesh.faces())
      p.push_back(plane_normal(t, f));
    t.set_polarities(p);
    check("no T2 above the threshold", perform_t2_transitions(t, T2Parameters{0.5 * std::sqrt(3.0) * eps * eps * 0.99}, 0) == 0);
    const unsigned int n = perform_t2_transitions(t, T2Parameters{0.01}, 0);
    check("one T2", n == 1, std::to_string(n));
    check("invariants after the T2", t.check_invariants().empty(), t.check_invariants());
    check("V, E, F = 8, 12, 6 (the cube)", t.n_vertices() == 8 && t.n_bonds() == 12 && t.n_cells() == 6,
          std::to_string(t.n_vertices()) + ", " + std::to_string(t.n_bonds()) + ", " + std::to_string(t.n_cells()));
    check("six squares", side_counts(t) == std::vector<unsigned int>(6, 4));
    // The merged junction: the one not at a cube corner.
    double worst = 0;
    for (const auto v : t.mesh.vertices())
      {
        const Vec3 y = to_vec3(t.mesh.point(v));
        if (y.x > 0.5 && y.y > 0.5 && y.z > 0.5)
          worst = std::max(worst, norm(y - Vec3{1 - eps / 3, 1 - eps / 3, 1 - eps / 3}));
      }
    check_close("merged junction at the triangle's centre (1 - eps/3)(1, 1, 1)", worst, 0, 1e-14);
    double polarity_error = 0;
    for (const auto f : t.mesh.faces())
      polarity_error = std::max(polarity_error, norm(plane_normal(t, f) - to_vec3(t.polarity[f])));
    check_close("polarities stay with their cells", polarity_error, 0, 1e-12);
  }
  {
    // Two cut corners on one edge (7 and 3 share the edge x = y = 1): the two
    // triangles are not neighbours, both are removed in one call.
    Tissue t = cut_cube({7, 3}, eps);
    check("two cut corners: V, E, F = 12, 18, 8", t.n_vertices() == 12 && t.n_bonds() == 18 && t.n_cells() == 8);
    const unsigned int n = perform_t2_transitions(t, T2Parameters{0.01}, 0);
    check("two T2s give the cube", n == 2 && t.n_cells() == 6 && side_counts(t) == std::vector<unsigned int>(6, 4) &&
                                     t.check_invariants().empty(),
          std::to_string(n) + " T2s, " + std::to_string(t.n_cells()) + " cells");
  }
  {
    // A tetrahedron: all four cells are triangles with triangular neighbours;
    // a T2 would leave 2-gons, so none is done.
    const std::vector<Vec3> x = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    Tissue t = convex_polyhedron(x, {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
    check("tetrahedron: no T2 (neighbours are triangles)", perform_t2_transitions(t, T2Parameters{100}, 0) == 0 &&
                                                             t.n_cells() == 4);
  }
  return result();
}
