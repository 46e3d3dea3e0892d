#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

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
    // The directors at the cell's vertices (the eigenvectors of Q's largest eigenvalue).
    std::array<Tensor<1, 3>, GeometryInfo<3>::vertices_per_cell>
    vertex_directors(const FiniteElement<3> &fe, const std::vector<types::global_dof_index> &dofs,
                     const TrilinosWrappers::MPI::Vector &q)
    {
      std::array<Tensor<1, 3>, GeometryInfo<3>::vertices_per_cell> directors;
      for (unsigned int v = 0; v < directors.size(); ++v)
        {
          std::array<double, nematic::n_components<3>()> coordinates;
          for (unsigned int a = 0; a < coordinates.size(); ++a)
            coordinates[a] = q[dofs[fe.component_to_system_index(a, v)]];
          directors[v] = eigenvectors(symmetrize(nematic::tensor<3>(coordinates)))[0].second; // descending
        }
      return directors;
    }

    // The line is where Q's largest eigenvalue is degenerate (the uniaxial core of negative
    // order), a curve. On a pierced face it crosses where the gap g = lambda_1 - lambda_2 of the
    // interpolated Q vanishes: near it g^2 is a smooth quadratic form of the position (that of
    // the two-dimensional block which degenerates), so its minimum is found by sampling the face
    // on a grid and fitting a quadratic to g^2 around the best sample. Returns the point in real
    // space (the cell's Q1 geometry).
    Point<3>
    crossing_point(const DoFHandler<3>::active_cell_iterator &cell, const std::vector<types::global_dof_index> &dofs,
                   const TrilinosWrappers::MPI::Vector &q, const unsigned int face)
    {
      const FiniteElement<3> &fe   = cell->get_fe();
      const unsigned int      axis = face / 2;
      std::vector<double>     values(dofs.size());
      for (unsigned int i = 0; i < dofs.size(); ++i)
        values[i] = q[dofs[i]];
      auto unit_point = [&](const double s, const double t) {
        Point<3>     p;
        unsigned int k = 0;
        for (unsigned int d = 0; d < 3; ++d)
          p[d] = d == axis ? double(face % 2) : (k++ == 0 ? s : t);
        return p;
      };
      auto squared_gap = [&](const Point<3> &p) {
        std::array<double, nematic::n_components<3>()> coordinates{};
        for (unsigned int i = 0; i < dofs.size(); ++i)
          coordinates[fe.system_to_component_index(i).first] += values[i] * fe.shape_value(i, p);
        const auto lambda = eigenvalues(symmetrize(nematic::tensor<3>(coordinates))); // descending
        return (lambda[0] - lambda[1]) * (lambda[0] - lambda[1]);
      };
      constexpr unsigned int n = 9; // samples per direction
      const double           h = 1.0 / (n - 1);
      std::array<std::array<double, n>, n> g2;
      unsigned int                         best_i = 0, best_j = 0;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            g2[i][j] = squared_gap(unit_point(i * h, j * h));
            if (g2[i][j] < g2[best_i][best_j])
              best_i = i, best_j = j;
          }
      // Least-squares quadratic c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2 over the 3 x 3
      // samples around the best one (x, y in sample spacings from the patch's centre).
      const unsigned int ci = std::clamp(best_i, 1u, n - 2), cj = std::clamp(best_j, 1u, n - 2);
      FullMatrix<double> normal(6, 6);
      dealii::Vector<double> right(6), c(6);
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          {
            const double basis[6] = {1., double(di), double(dj), double(di * di), double(di * dj), double(dj * dj)};
            for (unsigned int r = 0; r < 6; ++r)
              {
                right(r) += basis[r] * g2[ci + di][cj + dj];
                for (unsigned int k = 0; k < 6; ++k)
                  normal(r, k) += basis[r] * basis[k];
              }
          }
      normal.gauss_jordan();
      normal.vmult(c, right);
      double       s = best_i * h, t = best_j * h;
      const double det = 4 * c(3) * c(5) - c(4) * c(4);
      if (c(3) > 0 && det > 0)
        {
          // The stationary point of the quadratic, if it lies within the patch.
          const double x = (-2 * c(5) * c(1) + c(4) * c(2)) / det, y = (-2 * c(3) * c(2) + c(4) * c(1)) / det;
          if (std::abs(x) <= 1 && std::abs(y) <= 1)
            {
              s = std::clamp((ci + x) * h, 0., 1.);
              t = std::clamp((cj + y) * h, 0., 1.);
            }
        }
      return StaticMappingQ1<3>::mapping.transform_unit_to_real_cell(cell, unit_point(s, t));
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

    // The faces of the cell that a line pierces (dofs: the cell's, filled here).
    std::vector<unsigned int>
    pierced_faces_of(const DoFHandler<3>::active_cell_iterator &cell, std::vector<types::global_dof_index> &dofs,
                     const TrilinosWrappers::MPI::Vector &q)
    {
      cell->get_dof_indices(dofs);
      const auto                directors = vertex_directors(cell->get_fe(), dofs, q);
      std::vector<unsigned int> faces;
      for (const unsigned int f : cell->face_indices())
        if (pierced(directors, f))
          faces.push_back(f);
      return faces;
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

  std::vector<bool>
  disclination_cells(const DoFHandler<3> &dof_handler, const TrilinosWrappers::MPI::Vector &q)
  {
    std::vector<bool>                    marked(dof_handler.get_triangulation().n_active_cells(), false);
    std::vector<types::global_dof_index> dofs(dof_handler.get_fe().n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        marked[cell->active_cell_index()] = !pierced_faces_of(cell, dofs, q).empty();
    return marked;
  }


  Disclinations
  find_disclinations(const DoFHandler<3> &dof_handler, const TrilinosWrappers::MPI::Vector &q,
                     const MPI_Comm communicator)
  {
    std::vector<std::pair<Point<3>, Point<3>>>     local; // pierced faces: centre, crossing point
    std::vector<std::pair<Point<3>, Point<3>>>     links; // centres of pierced faces on one line
    // Segments of cells with two pierced faces: the cell's centre (their order), the crossing
    // points, and a face centre (its line).
    std::vector<std::tuple<Point<3>, Point<3>, Point<3>, Point<3>>> local_segments;
    std::vector<types::global_dof_index>           dofs(dof_handler.get_fe().n_dofs_per_cell());
    double                                         smallest_cell = std::numeric_limits<double>::max();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          smallest_cell = std::min(smallest_cell, cell->minimum_vertex_distance());
          std::vector<Point<3>> pierced_faces, crossings;
          for (const unsigned int f : pierced_faces_of(cell, dofs, q))
            {
              const Point<3> centre = cell->face(f)->center();
              pierced_faces.push_back(centre);
              crossings.push_back(crossing_point(cell, dofs, q, f));
              if (evaluates_face(cell, f))
                local.emplace_back(centre, crossings.back());
              if (cell->has_periodic_neighbor(f))
                {
                  const auto neighbor = cell->periodic_neighbor(f);
                  links.emplace_back(centre, neighbor->face(cell->periodic_neighbor_face_no(f))->center());
                }
            }
          for (unsigned int k = 1; k < pierced_faces.size(); ++k)
            links.emplace_back(pierced_faces[0], pierced_faces[k]);
          if (pierced_faces.size() == 2)
            local_segments.emplace_back(cell->center(), crossings[0], crossings[1], pierced_faces[0]);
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
    // In the lexicographic order of the cells' centres, which do not depend on the partition.
    std::vector<std::tuple<Point<3>, Point<3>, Point<3>, Point<3>>> segments;
    for (const auto &part : Utilities::MPI::all_gather(communicator, local_segments))
      segments.insert(segments.end(), part.begin(), part.end());
    std::sort(segments.begin(), segments.end(), [](const auto &a, const auto &b) {
      const Point<3> &x = std::get<0>(a), &y = std::get<0>(b);
      return std::tie(x[0], x[1], x[2]) < std::tie(y[0], y[1], y[2]);
    });
    for (const auto &[centre, start, end, face] : segments)
      {
        DisclinationSegment segment;
        segment.start = start;
        segment.end   = end;
        segment.line  = line_of_set.at(sets.set_of(face));
        result.segments.push_back(segment);
      }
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


namespace topofem
{
  namespace
  {
    // The point of the segment [a, b] nearest to x.
    Point<3>
    nearest_on_segment(const Point<3> &x, const Point<3> &a, const Point<3> &b)
    {
      const Tensor<1, 3> ab     = b - a;
      const double       length = ab.norm_square();
      const double       s      = length > 0 ? std::clamp((x - a) * ab / length, 0., 1.) : 0.;
      return Point<3>(a + s * ab);
    }
  } // namespace

  void
  match_disclination_segments(Disclinations &current, const std::vector<DisclinationSegment> &previous,
                              const double dt)
  {
    if (previous.empty() || !(dt > 0))
      return;
    std::vector<unsigned int> segments_of_line(current.line_summaries.size());
    for (DisclinationSegment &segment : current.segments)
      {
        const Point<3> x       = segment.midpoint();
        Point<3>       nearest = previous[0].start;
        for (const DisclinationSegment &old : previous)
          {
            const Point<3> candidate = nearest_on_segment(x, old.start, old.end);
            if (x.distance_square(candidate) < x.distance_square(nearest))
              nearest = candidate;
          }
        Tensor<1, 3>       displacement = x - nearest;
        const Tensor<1, 3> along        = segment.end - segment.start;
        if (along.norm() > 0)
          displacement -= (displacement * along) / along.norm_square() * along;
        segment.normal_velocity = displacement / dt;
        current.line_summaries[segment.line].normal_speed += segment.normal_velocity.norm();
        ++segments_of_line[segment.line];
      }
    for (unsigned int k = 0; k < current.line_summaries.size(); ++k)
      if (segments_of_line[k] > 0)
        current.line_summaries[k].normal_speed /= segments_of_line[k];
  }
} // namespace topofem
