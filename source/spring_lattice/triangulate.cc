// Connectivity by CGAL: Delaunay triangulations of planar samples and convex
// hulls of samples of closed convex surfaces.
#include <topofem/spring_lattice/lattice_source.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/convex_hull_3.h>

#include <map>

namespace topofem::spring_lattice
{
  namespace
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  }

  std::vector<std::array<unsigned int, 3>>
  delaunay_triangles(const std::vector<std::array<double, 2>>   &points,
                     const std::function<bool(double, double)> &keep)
  {
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<unsigned int, Kernel>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb>;
    using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
    std::vector<std::pair<Kernel::Point_2, unsigned int>> input;
    for (unsigned int i = 0; i < points.size(); ++i)
      input.emplace_back(Kernel::Point_2(points[i][0], points[i][1]), i);
    Delaunay dt(input.begin(), input.end());
    std::vector<std::array<unsigned int, 3>> triangles;
    for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
      {
        const std::array<unsigned int, 3> t{f->vertex(0)->info(), f->vertex(1)->info(),
                                            f->vertex(2)->info()};
        const double cx = (points[t[0]][0] + points[t[1]][0] + points[t[2]][0]) / 3.;
        const double cy = (points[t[0]][1] + points[t[1]][1] + points[t[2]][1]) / 3.;
        if (keep(cx, cy))
          triangles.push_back(t); // CGAL faces are counter-clockwise
      }
    return triangles;
  }

  std::vector<std::array<unsigned int, 3>>
  convex_hull_triangles(const std::vector<Vec3> &points)
  {
    using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
    std::vector<Kernel::Point_3> input;
    std::map<std::array<double, 3>, unsigned int> index;
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        input.emplace_back(points[i][0], points[i][1], points[i][2]);
        index[{points[i][0], points[i][1], points[i][2]}] = i;
      }
    Mesh hull;
    CGAL::convex_hull_3(input.begin(), input.end(), hull);
    std::vector<std::array<unsigned int, 3>> triangles;
    for (const auto f : hull.faces())
      {
        std::array<unsigned int, 3> t{};
        unsigned int                k = 0;
        for (const auto v : CGAL::vertices_around_face(hull.halfedge(f), hull))
          {
            const auto &p = hull.point(v);
            if (k < 3)
              t[k] = index.at({p.x(), p.y(), p.z()});
            ++k;
          }
        if (k == 3)
          triangles.push_back(t); // outward (counter-clockwise seen from outside)
      }
    return triangles;
  }
} // namespace topofem::spring_lattice
