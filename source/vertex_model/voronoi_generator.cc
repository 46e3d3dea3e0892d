#include <CGAL/convex_hull_3.h>

#include <topofem/vertex_model/initial_tissue.h>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <random>
#include <stdexcept>

namespace topofem::vertex_model
{
  std::vector<Vec3>
  sphere_points(const unsigned int n, const PointDistribution distribution, const unsigned int seed)
  {
    std::vector<Vec3> p(n);
    if (distribution == PointDistribution::fibonacci)
      {
        const double golden = M_PI * (3.0 - std::sqrt(5.0));
        for (unsigned int i = 0; i < n; ++i)
          {
            const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(1.0 - z * z);
            p[i]           = {r * std::cos(golden * i), r * std::sin(golden * i), z};
          }
        return p;
      }
    std::mt19937_64                  rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (Vec3 &q : p)
      {
        do
          q = {normal(rng), normal(rng), normal(rng)};
        while (norm(q) < 1e-8);
        q = normalized(q);
      }
    if (distribution == PointDistribution::repulsion)
      {
        // Gradient steps on sum 1/r (Thomson), step scaled by the mean spacing.
        const double      spacing = std::sqrt(4 * M_PI / n);
        std::vector<Vec3> f(n);
        for (unsigned int it = 0; it < 200; ++it)
          {
            std::fill(f.begin(), f.end(), Vec3{});
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = i + 1; j < n; ++j)
                {
                  const Vec3   d  = p[i] - p[j];
                  const double r2 = dot(d, d) + 1e-12;
                  const Vec3   g  = (1.0 / (r2 * std::sqrt(r2))) * d;
                  f[i] += g;
                  f[j] -= g;
                }
            double fmax = 0;
            for (unsigned int i = 0; i < n; ++i)
              {
                f[i] = tangential(f[i], p[i]);
                fmax = std::max(fmax, norm(f[i]));
              }
            if (fmax == 0)
              break;
            for (unsigned int i = 0; i < n; ++i)
              p[i] = normalized(p[i] + (0.1 * spacing / fmax) * f[i]);
          }
      }
    return p;
  }

  namespace
  {
    Vec3
    circumcentre(const Vec3 &a, const Vec3 &b, const Vec3 &c)
    {
      const Vec3   ab = b - a, ac = c - a, n = cross(ab, ac);
      const double d = 2 * dot(n, n);
      return a + (1.0 / d) * (dot(ac, ac) * cross(n, ab) + dot(ab, ab) * cross(ac, n));
    }

  } // namespace

  Tissue
  dual_of_triangulation(const Mesh &tri, const bool on_unit_sphere)
  {
      std::vector<Vec3> junctions(tri.number_of_faces());
      for (const auto f : tri.faces())
        {
          std::vector<Vec3> x;
          for (const auto v : tri.vertices_around_face(tri.halfedge(f)))
            x.push_back(to_vec3(tri.point(v)));
          if (x.size() != 3)
            throw std::runtime_error("the mesh to be dualised is not a triangulation");
          junctions[f] = on_unit_sphere ? normalized(circumcentre(x[0], x[1], x[2]))
                                        : (1.0 / 3) * (x[0] + x[1] + x[2]);
          if (on_unit_sphere && dot(junctions[f], x[0] + x[1] + x[2]) < 0)
            junctions[f] = -junctions[f];
        }
      std::vector<std::vector<unsigned int>> cells;
      for (const auto v : tri.vertices())
        {
          std::vector<unsigned int> cell;
          for (const auto h : tri.halfedges_around_target(tri.halfedge(v)))
            {
              if (tri.is_border(h))
                throw std::runtime_error("the mesh to be dualised is not closed");
              cell.push_back(static_cast<unsigned int>(tri.face(h)));
            }
          // Make the cell counter-clockwise about the outward direction.
          Vec3 centre, vector_area;
          for (const unsigned int j : cell)
            centre += junctions[j];
          centre *= 1.0 / cell.size();
          for (std::size_t i = 0; i < cell.size(); ++i)
            vector_area += cross(junctions[cell[i]] - centre, junctions[cell[(i + 1) % cell.size()]] - centre);
          const Vec3 outward = on_unit_sphere ? to_vec3(tri.point(v)) : Vec3{};
          if (on_unit_sphere ? dot(vector_area, outward) < 0 : true)
            std::reverse(cell.begin(), cell.end());
          cells.push_back(cell);
        }
      return Tissue::from_polygons(junctions, cells);
  }

  Tissue
  voronoi_tissue(const std::vector<Vec3> &points)
  {
    if (points.size() < 4)
      throw std::runtime_error("a spherical Voronoi tissue needs at least 4 points");
    std::vector<Point> pts;
    for (const Vec3 &p : points)
      pts.emplace_back(p.x, p.y, p.z);
    Mesh hull;
    CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
    if (hull.number_of_vertices() != points.size())
      throw std::runtime_error("some points are not vertices of their convex hull (repeated points?)");
    // convex_hull_3 may produce non-triangular faces for coplanar points;
    // the points here are in general position, but check.
    for (const auto f : hull.faces())
      if (hull.degree(f) != 3)
        throw std::runtime_error("four or more points are cocircular; perturb the points");
    // The hull's element order follows CGAL's internal containers (it differed
    // between runs of the same seed). Rebuild it canonically: vertices in the
    // order of the points, faces sorted by their point indices, each face
    // starting at its smallest index, so that cells, junctions and every sum
    // over them are the same in every run.
    std::map<std::array<double, 3>, unsigned int> index_of;
    for (unsigned int i = 0; i < points.size(); ++i)
      index_of[{points[i].x, points[i].y, points[i].z}] = i;
    std::vector<std::array<unsigned int, 3>> faces;
    for (const auto f : hull.faces())
      {
        std::array<unsigned int, 3> face{};
        unsigned int                k = 0;
        for (const auto v : hull.vertices_around_face(hull.halfedge(f)))
          {
            const Point &q  = hull.point(v);
            const auto   it = index_of.find({q.x(), q.y(), q.z()});
            if (it == index_of.end())
              throw std::runtime_error("a convex-hull vertex is not one of the points");
            face[k++] = it->second;
          }
        std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
        faces.push_back(face);
      }
    std::sort(faces.begin(), faces.end());
    Mesh canonical;
    std::vector<Mesh::Vertex_index> vertex;
    for (const Point &q : pts)
      vertex.push_back(canonical.add_vertex(q));
    for (const auto &face : faces)
      if (canonical.add_face(vertex[face[0]], vertex[face[1]], vertex[face[2]]) == Mesh::null_face())
        throw std::runtime_error("the convex hull is not a closed triangulation");
    return dual_of_triangulation(canonical, true);
  }
} // namespace topofem::vertex_model
