#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe.h>

#include <topofem/active_nematic/disclination_lines.h>
#include <topofem/active_nematic/q_tensor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

namespace topofem
{
  using namespace dealii;

  namespace
  {
    // The directors at the cell's vertices (the eigenvectors of Q's largest eigenvalue) and
    // that eigenvalue, the local degree of order.
    struct VertexOrder
    {
      std::array<Tensor<1, 3>, GeometryInfo<3>::vertices_per_cell> directors;
      std::array<double, GeometryInfo<3>::vertices_per_cell>       largest_eigenvalues;
    };

    VertexOrder
    vertex_order(const FiniteElement<3> &fe, const std::vector<types::global_dof_index> &dofs,
                 const TrilinosWrappers::MPI::Vector &q)
    {
      VertexOrder order;
      for (unsigned int v = 0; v < order.directors.size(); ++v)
        {
          std::array<double, nematic::n_components<3>()> coordinates;
          for (unsigned int a = 0; a < coordinates.size(); ++a)
            coordinates[a] = q[dofs[fe.component_to_system_index(a, v)]];
          const auto eigen              = eigenvectors(symmetrize(nematic::tensor<3>(coordinates))); // descending
          order.directors[v]            = eigen[0].second;
          order.largest_eigenvalues[v] = eigen[0].first;
        }
      return order;
    }

    // Where the line crosses a pierced face, within the face: its vertices weighted by how much
    // less ordered they are than the face's best-ordered vertex (the core melts the order), so
    // that the point moves continuously with the core; the centre if the order is uniform.
    Point<3>
    crossing_point(const DoFHandler<3>::active_cell_iterator &cell, const VertexOrder &order, const unsigned int face)
    {
      double largest = -std::numeric_limits<double>::max();
      for (unsigned int k = 0; k < 4; ++k)
        largest = std::max(largest, order.largest_eigenvalues[GeometryInfo<3>::face_to_cell_vertices(face, k)]);
      Point<3> point;
      double   total = 0;
      for (unsigned int k = 0; k < 4; ++k)
        {
          const unsigned int v = GeometryInfo<3>::face_to_cell_vertices(face, k);
          const double       w = largest - order.largest_eigenvalues[v];
          point += w * cell->vertex(v);
          total += w;
        }
      return total > 1e-12 * std::abs(largest) ? Point<3>(point / total) : cell->face(face)->center();
    }

    // True if the director, carried around the face's vertices with the sign that keeps it
    // closest, comes back reversed: it is flipped once per edge whose directors point apart, so
    // it returns reversed when an odd number of edges do.
    bool
    pierced(const std::array<Tensor<1, 3>, GeometryInfo<3>::vertices_per_cell> &directors, const unsigned int face)
    {
      const unsigned int loop[4] = {0, 1, 3, 2}; // a face's vertices are numbered lexicographically
      unsigned int       flips   = 0;
      for (unsigned int k = 0; k < 4; ++k)
        flips += directors[GeometryInfo<3>::face_to_cell_vertices(face, loop[k])] *
                   directors[GeometryInfo<3>::face_to_cell_vertices(face, loop[(k + 1) % 4])] <
                 0;
      return flips % 2 == 1;
    }

    // Whether this cell evaluates its face f, so that every face is counted once.
    bool
    evaluates_face(const DoFHandler<3>::active_cell_iterator &cell, const unsigned int f)
    {
      if (cell->face(f)->has_children())
        return false; // the finer neighbours evaluate the subfaces
      if (cell->at_boundary(f) && !cell->has_periodic_neighbor(f))
        return true;
      const bool periodic = cell->at_boundary(f);
      if (periodic ? cell->periodic_neighbor_is_coarser(f) : cell->neighbor_is_coarser(f))
        return true;
      const auto neighbor = periodic ? cell->periodic_neighbor(f) : cell->neighbor(f);
      return cell->id() < neighbor->id();
    }
  } // namespace

  namespace
  {
    // Union-find over piercing points, keyed by their rounded coordinates.
    class PiercingSets
    {
    public:
      explicit PiercingSets(const double resolution)
        : resolution(resolution)
      {}

      void
      join(const Point<3> &a, const Point<3> &b)
      {
        const unsigned int ra = root(index(a)), rb = root(index(b));
        if (ra != rb)
          parent[ra] = rb;
      }

      // The set of a point that was joined before.
      unsigned int
      set_of(const Point<3> &x)
      {
        return root(index(x));
      }

    private:
      unsigned int
      index(const Point<3> &x)
      {
        const std::array<long long, 3> key = {{std::llround(x[0] / resolution), std::llround(x[1] / resolution),
                                               std::llround(x[2] / resolution)}};
        const auto [it, added] = indices.emplace(key, parent.size());
        if (added)
          parent.push_back(parent.size());
        return it->second;
      }

      unsigned int
      root(unsigned int i)
      {
        while (parent[i] != i)
          i = parent[i] = parent[parent[i]];
        return i;
      }

      double                                          resolution;
      std::map<std::array<long long, 3>, unsigned int> indices;
      std::vector<unsigned int>                        parent;
    };
  } // namespace

  Disclinations
  find_disclinations(const DoFHandler<3> &dof_handler, const TrilinosWrappers::MPI::Vector &q,
                     const MPI_Comm communicator)
  {
    std::vector<std::pair<Point<3>, Point<3>>>     local; // pierced faces: centre, crossing point
    std::vector<std::pair<Point<3>, Point<3>>>     links; // centres of pierced faces on one line
    std::vector<types::global_dof_index>           dofs(dof_handler.get_fe().n_dofs_per_cell());
    double                                         smallest_cell = std::numeric_limits<double>::max();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          smallest_cell = std::min(smallest_cell, cell->minimum_vertex_distance());
          cell->get_dof_indices(dofs);
          const VertexOrder     order = vertex_order(cell->get_fe(), dofs, q);
          std::vector<Point<3>> pierced_faces;
          for (const unsigned int f : cell->face_indices())
            if (pierced(order.directors, f))
              {
                const Point<3> centre = cell->face(f)->center();
                pierced_faces.push_back(centre);
                if (evaluates_face(cell, f))
                  local.emplace_back(centre, crossing_point(cell, order, f));
                if (cell->has_periodic_neighbor(f))
                  {
                    const auto neighbor = cell->periodic_neighbor(f);
                    links.emplace_back(centre, neighbor->face(cell->periodic_neighbor_face_no(f))->center());
                  }
              }
          for (unsigned int k = 1; k < pierced_faces.size(); ++k)
            links.emplace_back(pierced_faces[0], pierced_faces[k]);
          if (pierced_faces.size() == 1) // a line ends in no cell; keep it as its own set
            links.emplace_back(pierced_faces[0], pierced_faces[0]);
        }
    std::vector<std::pair<Point<3>, Point<3>>> faces;
    for (const auto &part : Utilities::MPI::all_gather(communicator, local))
      faces.insert(faces.end(), part.begin(), part.end());
    std::sort(faces.begin(), faces.end(), [](const auto &a, const auto &b) {
      return std::tie(a.first[0], a.first[1], a.first[2]) < std::tie(b.first[0], b.first[1], b.first[2]);
    });
    Disclinations result;
    for (const auto &face : faces)
      result.piercings.push_back(face.second);
    PiercingSets sets(1e-6 * Utilities::MPI::min(smallest_cell, communicator));
    for (const auto &part : Utilities::MPI::all_gather(communicator, links))
      for (const auto &[a, b] : part)
        sets.join(a, b);
    // Every joined point is a pierced face's centre and every piercing was joined (with itself at
    // least), so the sets of the piercings are all the lines.
    std::map<unsigned int, unsigned int> line_of_set;
    for (const auto &[centre, x] : faces)
      {
        const auto [it, added] = line_of_set.emplace(sets.set_of(centre), line_of_set.size());
        result.line_of_piercing.push_back(it->second);
        if (added)
          result.line_summaries.emplace_back();
        DisclinationLine &line = result.line_summaries[it->second];
        ++line.piercings;
        line.centroid += x;
      }
    for (DisclinationLine &line : result.line_summaries)
      line.centroid /= line.piercings;
    for (unsigned int k = 0; k < result.piercings.size(); ++k)
      result.line_summaries[result.line_of_piercing[k]].radius +=
        result.piercings[k].distance(result.line_summaries[result.line_of_piercing[k]].centroid);
    for (DisclinationLine &line : result.line_summaries)
      line.radius /= line.piercings;
    return result;
  }


  void
  match_disclination_lines(std::vector<DisclinationLine> &current, const std::vector<DisclinationLine> &previous,
                           const double dt)
  {
    if (previous.empty() || !(dt > 0))
      return;
    for (DisclinationLine &line : current)
      {
        const auto nearest = std::min_element(previous.begin(), previous.end(), [&](const auto &a, const auto &b) {
          return line.centroid.distance(a.centroid) < line.centroid.distance(b.centroid);
        });
        line.velocity    = (line.centroid - nearest->centroid) / dt;
        line.radius_rate = (line.radius - nearest->radius) / dt;
      }
  }
} // namespace topofem
