// Reading triangulated surfaces with CGAL (OFF, STL, OBJ, PLY).
#include <topofem/core/input_file.h>
#include <topofem/spring_lattice/lattice_source.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace topofem::spring_lattice
{
  SampledSurface
  read_surface_file(const std::filesystem::path &file, const double scale)
  {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Mesh   = CGAL::Surface_mesh<Kernel::Point_3>;
    if (file.extension() == ".msh")
      return read_gmsh_surface(file, scale);
    if (const std::string problem = ply_header_problem(file); !problem.empty())
      throw std::runtime_error(problem);
    // As Polygon_mesh_processing::IO::read_polygon_mesh, with the soup checked before CGAL repairs it
    // (found by benchmarks/fuzz: from a PLY file without a coordinate property CGAL 5.5 reads faces
    // naming vertices that do not exist, and its repair reads past the points).
    std::vector<Kernel::Point_3>          points;
    std::vector<std::vector<std::size_t>> faces;
    if (!CGAL::IO::read_polygon_soup(file.string(), points, faces) || points.empty() || faces.empty())
      throw std::runtime_error("cannot read a polygon surface from '" + file.string() + "'");
    for (std::size_t v = 0; v < points.size(); ++v)
      if (!std::isfinite(points[v].x()) || !std::isfinite(points[v].y()) || !std::isfinite(points[v].z()))
        throw std::runtime_error("'" + file.string() + "': vertex " + std::to_string(v) + " has a non-finite coordinate");
    for (std::size_t f = 0; f < faces.size(); ++f)
      for (const std::size_t v : faces[f])
        if (v >= points.size())
          throw std::runtime_error("'" + file.string() + "': face " + std::to_string(f) + " names vertex " +
                                   std::to_string(v) + ", but there are " + std::to_string(points.size()));
    namespace PMP = CGAL::Polygon_mesh_processing;
    PMP::repair_polygon_soup(points, faces);
    PMP::orient_polygon_soup(points, faces);
    Mesh mesh;
    if (!PMP::is_polygon_soup_a_polygon_mesh(faces))
      throw std::runtime_error("cannot read a polygon surface from '" + file.string() + "'");
    PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
    if (mesh.is_empty())
      throw std::runtime_error("cannot read a polygon surface from '" + file.string() + "'");
    if (!CGAL::is_triangle_mesh(mesh))
      CGAL::Polygon_mesh_processing::triangulate_faces(mesh);

    SampledSurface s;
    std::vector<unsigned int> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
    for (const auto v : mesh.vertices())
      {
        index[v.idx()] = s.points.size();
        const auto &p  = mesh.point(v);
        s.points.push_back(Vec3{{scale * p.x(), scale * p.y(), scale * p.z()}});
        s.normals.push_back(Vec3());
      }
    for (const auto f : mesh.faces())
      {
        std::array<unsigned int, 3> t{};
        unsigned int                k = 0;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          t[k++ % 3] = index[v.idx()];
        s.triangles.push_back(t);
        // Area-weighted vertex normals: add the (unnormalised) face normal.
        const Vec3 n = dealii::cross_product_3d(s.points[t[1]] - s.points[t[0]],
                                                s.points[t[2]] - s.points[t[0]]);
        for (unsigned int v : t)
          s.normals[v] += n;
      }
    for (unsigned int i = 0; i < s.points.size(); ++i)
      {
        const double l = s.normals[i].norm();
        if (l == 0.)
          throw std::runtime_error("'" + file.string() + "' has a vertex without a face");
        s.normals[i] /= l;
        s.arc_length.push_back(s.points[i].norm());
      }
    return s;
  }
} // namespace topofem::spring_lattice
