#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <topofem/vertex_model/initial_tissue.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace topofem::vertex_model
{
  Tissue
  read_mesh_tissue(const std::filesystem::path &file, const bool dual)
  {
    if (!std::filesystem::exists(file))
      throw std::runtime_error("the mesh file '" + file.string() + "' does not exist");
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(file.string(), mesh) || mesh.is_empty())
      throw std::runtime_error("cannot read '" + file.string() +
                               "' as a polygon mesh (formats: OFF, OBJ, PLY, STL, VTP, GOCAD)");
    if (dual)
      return dual_of_triangulation(mesh, false);
    // Copy into a fresh tissue so that indices are contiguous and the property maps exist.
    std::vector<Vec3>                      points;
    std::vector<std::vector<unsigned int>> cells;
    std::map<Mesh::Vertex_index, unsigned int> index;
    for (const auto v : mesh.vertices())
      {
        index[v] = points.size();
        points.push_back(to_vec3(mesh.point(v)));
      }
    for (const auto f : mesh.faces())
      {
        std::vector<unsigned int> cell;
        for (const auto v : mesh.vertices_around_face(mesh.halfedge(f)))
          cell.push_back(index[v]);
        cells.push_back(cell);
      }
    return Tissue::from_polygons(points, cells);
  }

  Tissue
  regular_polygon_tissue(const unsigned int sides, const double side)
  {
    if (sides < 3)
      throw std::runtime_error("a polygon needs at least 3 sides");
    const double              r = side / (2 * std::sin(M_PI / sides));
    std::vector<Vec3>         points;
    std::vector<unsigned int> cell;
    for (unsigned int i = 0; i < sides; ++i)
      {
        points.push_back({r * std::cos(2 * M_PI * i / sides), r * std::sin(2 * M_PI * i / sides), 0});
        cell.push_back(i);
      }
    return Tissue::from_polygons(points, {cell});
  }
} // namespace topofem::vertex_model
