#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/core/input_file.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <map>
#include <stdexcept>

namespace topofem::vertex_model
{
  namespace
  {
    // gmsh .msh, ASCII, format 2.2 or 4.1: the surface elements (3-node
    // triangles, type 2, and 4-node quadrangles, type 3) as polygons, in the
    // file's orientation; nodes used by no surface element are dropped.
    Mesh
    read_gmsh(const std::filesystem::path &file)
    {
      std::ifstream in(file);
      const std::string where = "gmsh file '" + file.string() + "': ";
      std::string   section;
      double        version = 0;
      std::map<long, Vec3>             nodes;
      std::vector<std::vector<long>>   elements;
      auto element = [&](int type, std::istream &line) {
        const int n = type == 2 ? 3 : (type == 3 ? 4 : 0);
        std::vector<long> e(n);
        for (long &v : e)
          if (!(line >> v))
            throw std::runtime_error(where + "an element of type " + std::to_string(type) + " needs " +
                                     std::to_string(n) + " node tags");
        if (n > 0)
          elements.push_back(e);
      };
      // Format 4: "numEntityBlocks numItems minTag maxTag"; returns the blocks.
      auto block_count = [&]() {
        long blocks = 0, n = 0, lo = 0, hi = 0;
        in >> blocks >> n >> lo >> hi;
        if (!in || blocks < 0)
          throw std::runtime_error(where + "'numEntityBlocks numItems minTag maxTag' expected");
        return blocks;
      };
      while (in >> section)
        {
          if (section == "$MeshFormat")
            {
              int binary = 0, size = 0;
              in >> version >> binary >> size;
              if (binary != 0)
                throw std::runtime_error(where + "binary .msh is not supported (save as ASCII)");
              if (version < 2 || version >= 5)
                throw std::runtime_error(where + "format version " + std::to_string(version) +
                                         " (2.2 and 4.1 are read)");
            }
          else if (section == "$Nodes" && version >= 4)
            {
              const long blocks = block_count();
              for (long b = 0; b < blocks; ++b)
                {
                  long dim, tag, parametric, count, lo;
                  if (!(in >> dim >> tag >> parametric >> count) || count < 0)
                    throw std::runtime_error(where + "'entityDim entityTag parametric numNodesInBlock' expected in $Nodes");
                  std::vector<long> tags;
                  for (long i = 0, t; i < count && in >> t; ++i)
                    tags.push_back(t);
                  for (long i = 0; i < count && in; ++i)
                    {
                      Vec3 x;
                      in >> x.x >> x.y >> x.z;
                      for (long k = 0; k < (parametric ? dim : 0); ++k)
                        in >> lo; // parametric coordinates, not used
                      nodes[tags[i]] = x;
                    }
                }
            }
          else if (section == "$Nodes")
            {
              long n = 0;
              in >> n;
              for (long i = 0; i < n && in; ++i)
                {
                  long id;
                  Vec3 x;
                  in >> id >> x.x >> x.y >> x.z;
                  nodes[id] = x;
                }
            }
          else if (section == "$Elements" && version >= 4)
            {
              const long blocks = block_count();
              for (long b = 0; b < blocks; ++b)
                {
                  long dim, tag, type, count;
                  if (!(in >> dim >> tag >> type >> count))
                    throw std::runtime_error(where + "'entityDim entityTag elementType numElementsInBlock' expected in $Elements");
                  std::string line;
                  std::getline(in, line);
                  for (long i = 0; i < count && std::getline(in, line); ++i)
                    {
                      std::istringstream l(line);
                      long               id;
                      l >> id;
                      element(static_cast<int>(type), l);
                    }
                }
            }
          else if (section == "$Elements")
            {
              long n = 0;
              in >> n;
              std::string line;
              std::getline(in, line);
              for (long i = 0; i < n && std::getline(in, line); ++i)
                {
                  std::istringstream l(line);
                  long               id, tags;
                  int                type;
                  l >> id >> type >> tags;
                  for (long k = 0, t; k < tags && l >> t; ++k)
                    ;
                  element(type, l);
                }
            }
          if (!in)
            throw std::runtime_error(where + "malformed section " + section);
        }
      if (version == 0)
        throw std::runtime_error(where + "no $MeshFormat section");
      if (elements.empty())
        throw std::runtime_error(where + "no triangles or quadrangles");
      Mesh                                mesh;
      std::map<long, Mesh::Vertex_index>  vertex;
      for (const auto &e : elements)
        {
          std::vector<Mesh::Vertex_index> corners;
          for (const long id : e)
            {
              const auto node = nodes.find(id);
              if (node == nodes.end())
                throw std::runtime_error(where + "an element uses the undefined node " + std::to_string(id));
              auto v = vertex.find(id);
              if (v == vertex.end())
                v = vertex.emplace(id, mesh.add_vertex(Point(node->second.x, node->second.y, node->second.z))).first;
              corners.push_back(v->second);
            }
          if (mesh.add_face(corners) == Mesh::null_face())
            throw std::runtime_error(where + "the elements do not form an oriented manifold surface");
        }
      return mesh;
    }
  } // namespace

  Tissue
  read_mesh_tissue(const std::filesystem::path &file, const bool dual)
  {
    if (!path_exists(file))
      throw std::runtime_error("the mesh file '" + file.string() + "' does not exist");
    Mesh mesh;
    if (file.extension() == ".msh")
      mesh = read_gmsh(file);
    else if (const std::string problem = ply_header_problem(file); !problem.empty())
      throw std::runtime_error(problem);
    else if (!CGAL::IO::read_polygon_mesh(file.string(), mesh) || mesh.is_empty())
      throw std::runtime_error("cannot read '" + file.string() +
                               "' as a polygon mesh (formats: OFF, OBJ, PLY, STL, VTP, GOCAD; gmsh .msh)");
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
