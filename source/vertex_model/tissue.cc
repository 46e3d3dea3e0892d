#include <topofem/vertex_model/tissue.h>

#include <stdexcept>

namespace topofem::vertex_model
{
  Vec3
  solve_3x3(const double M[3][3], const Vec3 &b)
  {
    // Cramer's rule; the matrices here are small, symmetric and well scaled.
    const double c00 = M[1][1] * M[2][2] - M[1][2] * M[2][1];
    const double c01 = M[1][2] * M[2][0] - M[1][0] * M[2][2];
    const double c02 = M[1][0] * M[2][1] - M[1][1] * M[2][0];
    const double det = M[0][0] * c00 + M[0][1] * c01 + M[0][2] * c02;
    const double scale =
      std::abs(M[0][0]) + std::abs(M[1][1]) + std::abs(M[2][2]) + 1e-300;
    if (std::abs(det) < 1e-14 * scale * scale * scale)
      return {};
    const double c10 = M[0][2] * M[2][1] - M[0][1] * M[2][2];
    const double c11 = M[0][0] * M[2][2] - M[0][2] * M[2][0];
    const double c12 = M[0][1] * M[2][0] - M[0][0] * M[2][1];
    const double c20 = M[0][1] * M[1][2] - M[0][2] * M[1][1];
    const double c21 = M[0][2] * M[1][0] - M[0][0] * M[1][2];
    const double c22 = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    // inverse = adjugate / det, adjugate = transpose of cofactors
    return {(c00 * b.x + c10 * b.y + c20 * b.z) / det,
            (c01 * b.x + c11 * b.y + c21 * b.z) / det,
            (c02 * b.x + c12 * b.y + c22 * b.z) / det};
  }

  Tissue::Tissue()
  {
    attach_property_maps();
  }

  Tissue::Tissue(const Tissue &other)
    : mesh(other.mesh)
  {
    attach_property_maps();
  }

  Tissue &
  Tissue::operator=(const Tissue &other)
  {
    mesh = other.mesh;
    attach_property_maps();
    return *this;
  }

  void
  Tissue::attach_property_maps()
  {
    // add_property_map returns the existing map if one of that name exists.
    polarity  = mesh.add_property_map<Mesh::Face_index, Vector>("f:polarity", Vector(0, 0, 0)).first;
    area      = mesh.add_property_map<Mesh::Face_index, double>("f:area", 0.).first;
    perimeter = mesh.add_property_map<Mesh::Face_index, double>("f:perimeter", 0.).first;
    force     = mesh.add_property_map<Mesh::Vertex_index, Vector>("v:force", Vector(0, 0, 0)).first;
    velocity  = mesh.add_property_map<Mesh::Vertex_index, Vector>("v:velocity", Vector(0, 0, 0)).first;
  }

  Tissue
  Tissue::from_polygons(const std::vector<Vec3> &points, const std::vector<std::vector<unsigned int>> &cells)
  {
    Tissue                          t;
    std::vector<Mesh::Vertex_index> v;
    v.reserve(points.size());
    for (const Vec3 &p : points)
      v.push_back(t.mesh.add_vertex(Point(p.x, p.y, p.z)));
    for (std::size_t c = 0; c < cells.size(); ++c)
      {
        if (cells[c].size() < 3)
          throw std::runtime_error("cell " + std::to_string(c) + " has fewer than 3 junctions");
        std::vector<Mesh::Vertex_index> corners;
        for (const unsigned int i : cells[c])
          corners.push_back(v.at(i));
        if (t.mesh.add_face(corners) == Mesh::null_face())
          throw std::runtime_error("cell " + std::to_string(c) +
                                   " cannot be added: the cells do not form an oriented manifold "
                                   "surface there (repeated junction, or a bond shared by more "
                                   "than two cells or traversed twice in the same direction)");
      }
    for (const auto vertex : t.mesh.vertices())
      if (t.mesh.is_isolated(vertex))
        throw std::runtime_error("a junction belongs to no cell");
    return t;
  }

  bool
  Tissue::is_closed() const
  {
    for (const auto h : mesh.halfedges())
      if (mesh.is_border(h))
        return false;
    return true;
  }

  Network
  Tissue::network() const
  {
    if (mesh.has_garbage())
      throw std::logic_error("Tissue::network(): the mesh has garbage; call collect_garbage()");
    Network n;
    n.n_vertices = mesh.number_of_vertices();
    n.n_cells    = mesh.number_of_faces();
    n.cell_start.reserve(n.n_cells + 1);
    n.cell_start.push_back(0);
    for (const auto f : mesh.faces())
      {
        for (const auto h : mesh.halfedges_around_face(mesh.halfedge(f)))
          {
            // Corner = source of h; the bond (corner, next corner) is h.
            n.corner_vertex.push_back(static_cast<unsigned int>(mesh.source(h)));
            const auto g = mesh.face(mesh.opposite(h));
            n.corner_neighbour.push_back(g == Mesh::null_face() ? -1 : static_cast<int>(g));
          }
        n.cell_start.push_back(n.corner_vertex.size());
      }
    n.bonds.reserve(mesh.number_of_edges());
    for (const auto e : mesh.edges())
      {
        const auto h  = mesh.halfedge(e);
        const auto f0 = mesh.face(h), f1 = mesh.face(mesh.opposite(h));
        n.bonds.push_back({static_cast<unsigned int>(mesh.source(h)),
                           static_cast<unsigned int>(mesh.target(h)),
                           f0 == Mesh::null_face() ? -1 : static_cast<int>(f0),
                           f1 == Mesh::null_face() ? -1 : static_cast<int>(f1)});
      }
    return n;
  }

  std::vector<Vec3>
  Tissue::positions() const
  {
    std::vector<Vec3> x(mesh.number_of_vertices());
    for (const auto v : mesh.vertices())
      x[v] = to_vec3(mesh.point(v));
    return x;
  }

  void
  Tissue::set_positions(const std::vector<Vec3> &x)
  {
    for (const auto v : mesh.vertices())
      mesh.point(v) = Point(x[v].x, x[v].y, x[v].z);
  }

  std::vector<Vec3>
  Tissue::polarities() const
  {
    std::vector<Vec3> p(mesh.number_of_faces());
    for (const auto f : mesh.faces())
      p[f] = to_vec3(polarity[f]);
    return p;
  }

  void
  Tissue::set_polarities(const std::vector<Vec3> &p)
  {
    for (const auto f : mesh.faces())
      polarity[f] = Vector(p[f].x, p[f].y, p[f].z);
  }

  void
  Tissue::place_on_sphere(const double radius)
  {
    std::vector<Vec3> x = positions();
    Vec3              mean;
    for (const Vec3 &p : x)
      mean += p;
    mean *= 1.0 / x.size();
    for (Vec3 &p : x)
      p = radius * normalized(p - mean);
    set_positions(x);
  }

  std::string
  Tissue::check_invariants() const
  {
    const bool closed = is_closed();
    const long V = mesh.number_of_vertices(), E = mesh.number_of_edges(), F = mesh.number_of_faces();
    if (closed && V - E + F != 2)
      return "Euler characteristic V - E + F = " + std::to_string(V - E + F) + " (V = " +
             std::to_string(V) + ", E = " + std::to_string(E) + ", F = " + std::to_string(F) +
             "), not 2";
    Vec3 reference;
    bool first = true;
    for (const auto f : mesh.faces())
      {
        unsigned int sides = 0;
        Vec3         centre, vector_area;
        std::vector<Vec3> x;
        for (const auto v : mesh.vertices_around_face(mesh.halfedge(f)))
          {
            x.push_back(to_vec3(mesh.point(v)));
            centre += x.back();
            ++sides;
          }
        if (sides < 3)
          return "cell " + std::to_string(f) + " has " + std::to_string(sides) + " sides";
        centre *= 1.0 / sides;
        for (unsigned int i = 0; i < sides; ++i)
          vector_area += 0.5 * cross(x[i] - centre, x[(i + 1) % sides] - centre);
        const Vec3 outward = closed ? centre : (first ? vector_area : reference);
        if (first)
          reference = vector_area;
        first = false;
        if (dot(vector_area, outward) <= 0)
          return "cell " + std::to_string(f) + " is inverted";
      }
    for (const auto v : mesh.vertices())
      {
        const unsigned int degree = mesh.degree(v);
        if (degree < (closed ? 3u : 2u))
          return "junction " + std::to_string(v) + " has only " + std::to_string(degree) + " bonds";
      }
    return "";
  }

  void
  Tissue::collect_garbage()
  {
    if (mesh.has_garbage())
      mesh.collect_garbage();
  }
} // namespace topofem::vertex_model
