#include <topofem/vertex_model/t2.h>

#include <map>
#include <set>
#include <stdexcept>

namespace topofem::vertex_model
{
  namespace
  {
    double
    triangle_area(const Vec3 &a, const Vec3 &b, const Vec3 &c)
    {
      // The fan area about the mean equals the triangle's area.
      return 0.5 * norm(cross(b - a, c - a));
    }
  } // namespace

  bool
  needs_t2(const Network &network, const std::vector<Vec3> &x, const T2Parameters &parameters)
  {
    for (unsigned int a = 0; a < network.n_cells; ++a)
      if (network.n_sides(a) == 3)
        {
          const unsigned int *v = &network.corner_vertex[network.cell_start[a]];
          if (triangle_area(x[v[0]], x[v[1]], x[v[2]]) < parameters.area_threshold)
            return true;
        }
    return false;
  }

  unsigned int
  perform_t2_transitions(Tissue &tissue, const T2Parameters &parameters, const double sphere_radius)
  {
    const Mesh &mesh = tissue.mesh;
    // Triangles to remove, and how many sides each neighbour loses.
    std::set<Mesh::Face_index>                    removed;
    std::map<Mesh::Face_index, unsigned int>      lost; // sides a neighbour loses in this call
    std::map<Mesh::Vertex_index, unsigned int>    merged_into; // junction -> index of its T2
    std::vector<Vec3>                             merged_position;
    for (const auto f : mesh.faces())
      {
        if (mesh.degree(f) != 3 || lost.count(f))
          continue;
        std::vector<Mesh::Vertex_index> v;
        std::vector<Mesh::Face_index>   neighbours;
        bool                            allowed = true;
        for (const auto h : mesh.halfedges_around_face(mesh.halfedge(f)))
          {
            v.push_back(mesh.target(h));
            const auto g = mesh.face(mesh.opposite(h));
            if (g == Mesh::null_face() || removed.count(g) || mesh.degree(g) <= 3 + lost[g])
              allowed = false;
            neighbours.push_back(g);
          }
        if (!allowed)
          continue;
        const Vec3 x0 = to_vec3(mesh.point(v[0])), x1 = to_vec3(mesh.point(v[1])), x2 = to_vec3(mesh.point(v[2]));
        if (triangle_area(x0, x1, x2) >= parameters.area_threshold)
          continue;
        if (neighbours[0] == neighbours[1] || neighbours[1] == neighbours[2] || neighbours[0] == neighbours[2])
          continue;
        for (const auto u : v)
          if (mesh.degree(u) != 3 || mesh.is_border(u))
            allowed = false;
        if (!allowed)
          continue;
        Vec3 centre = (1.0 / 3) * (x0 + x1 + x2);
        if (sphere_radius > 0)
          centre = sphere_radius * normalized(centre);
        const unsigned int index = merged_position.size();
        merged_position.push_back(centre);
        for (const auto u : v)
          merged_into[u] = index;
        removed.insert(f);
        for (const auto g : neighbours)
          ++lost[g];
        // The third cells at the corners are the neighbours themselves (three-fold
        // junctions), so no other cell changes.
      }
    if (removed.empty())
      return 0;

    // Rebuild: kept junctions first, in order, then one per T2.
    std::map<Mesh::Vertex_index, unsigned int> index;
    std::vector<Vec3>                          points;
    for (const auto u : mesh.vertices())
      if (!merged_into.count(u))
        {
          index[u] = points.size();
          points.push_back(to_vec3(mesh.point(u)));
        }
    const unsigned int first_merged = points.size();
    points.insert(points.end(), merged_position.begin(), merged_position.end());
    std::vector<std::vector<unsigned int>> cells;
    std::vector<Vec3>                      polarity;
    for (const auto f : mesh.faces())
      {
        if (removed.count(f))
          continue;
        std::vector<unsigned int> cell;
        for (const auto u : mesh.vertices_around_face(mesh.halfedge(f)))
          {
            const auto         m = merged_into.find(u);
            const unsigned int i = m == merged_into.end() ? index.at(u) : first_merged + m->second;
            if (cell.empty() || cell.back() != i)
              cell.push_back(i);
          }
        while (cell.size() > 1 && cell.front() == cell.back())
          cell.pop_back();
        cells.push_back(cell);
        polarity.push_back(to_vec3(tissue.polarity[f]));
      }
    Tissue rebuilt = Tissue::from_polygons(points, cells);
    rebuilt.set_polarities(polarity);
    tissue = rebuilt;
    const std::string problem = tissue.check_invariants();
    if (!problem.empty())
      throw std::logic_error("invariant violated after T2 transitions: " + problem);
    return removed.size();
  }
} // namespace topofem::vertex_model
