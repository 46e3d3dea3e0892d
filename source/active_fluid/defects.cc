#include <deal.II/base/utilities.h>

#include <topofem/active_fluid/defects.h>
#include <topofem/core/atomic_file.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <numeric>
#include <optional>

namespace topofem
{
  using namespace dealii;

  namespace defect_geometry
  {
    int
    winding_number(const QuadValues &q)
    {
      const unsigned int cyclic[] = {0, 1, 3, 2};
      double             total    = 0;
      for (unsigned int k = 0; k < 4; ++k)
        {
          const Tensor<1, 2> &a = q[cyclic[k]], &b = q[cyclic[(k + 1) % 4]];
          // + 0.0: no signed zeros in atan2
          total += std::remainder(std::atan2(b[1] + 0.0, b[0] + 0.0) - std::atan2(a[1] + 0.0, a[0] + 0.0), 2 * M_PI);
        }
      // Each step turns by less than pi, so the total is 0 or +-2 pi.
      return total > M_PI ? 1 : total < -M_PI ? -1 : 0;
    }

    std::optional<Point<2>>
    bilinear_zero(const QuadValues &q)
    {
      double scale = 0;
      for (const auto &value : q)
        scale = std::max(scale, value.norm_square());
      Point<2> xi(0.5, 0.5);
      for (unsigned int iteration = 0; iteration < 50; ++iteration)
        {
          const double       s = xi[0], t = xi[1];
          const Tensor<1, 2> value = (1 - s) * (1 - t) * q[0] + s * (1 - t) * q[1] + (1 - s) * t * q[2] + s * t * q[3];
          const Tensor<1, 2> d_s   = (1 - t) * (q[1] - q[0]) + t * (q[3] - q[2]);
          const Tensor<1, 2> d_t   = (1 - s) * (q[2] - q[0]) + s * (q[3] - q[1]);
          const double       det   = d_s[0] * d_t[1] - d_s[1] * d_t[0];
          // A field that is nearly one-dimensional (one component at round-off
          // level) can wind by round-off; its zero is degenerate.
          if (std::abs(det) < 1e-3 * scale)
            return std::nullopt;
          Tensor<1, 2> step{{(value[0] * d_t[1] - value[1] * d_t[0]) / det,
                             (d_s[0] * value[1] - d_s[1] * value[0]) / det}};
          if (step.norm() > 0.5) // damped: stay near the square
            step *= 0.5 / step.norm();
          xi -= step;
          if (step.norm() < 1e-13)
            break;
        }
      const bool inside = xi[0] > -1e-8 && xi[0] < 1 + 1e-8 && xi[1] > -1e-8 && xi[1] < 1 + 1e-8;
      return inside ? std::optional<Point<2>>(xi) : std::nullopt;
    }
  } // namespace defect_geometry

  template <int dim>
  double
  Defects<dim>::line_length() const
  {
    double total = 0;
    for (const auto &line : lines)
      total += line.length;
    return total;
  }

  namespace
  {
    using defect_geometry::QuadValues;

    template <typename Object>
    Point<3>
    bilinear_point(const Object &quad, const Point<2> &xi)
    {
      const double s = xi[0], t = xi[1];
      return Point<3>((1 - s) * (1 - t) * quad->vertex(0) + s * (1 - t) * quad->vertex(1) +
                      (1 - s) * t * quad->vertex(2) + s * t * quad->vertex(3));
    }

    // Identifies points closer than `tolerance` (periodic images are computed by
    // a translation, so they agree only to round-off).
    class PointMerger
    {
    public:
      explicit PointMerger(const double tolerance)
        : tolerance(tolerance)
      {}

      unsigned int
      index(const Point<3> &x)
      {
        std::array<long long, 3> key;
        for (unsigned int d = 0; d < 3; ++d)
          key[d] = std::llround(x[d] / tolerance);
        for (long long i = -1; i <= 1; ++i)
          for (long long j = -1; j <= 1; ++j)
            for (long long k = -1; k <= 1; ++k)
              {
                const auto found = buckets.find({key[0] + i, key[1] + j, key[2] + k});
                if (found != buckets.end())
                  for (const unsigned int n : found->second)
                    if (points[n].distance(x) <= tolerance)
                      return n;
              }
        buckets[key].push_back(points.size());
        points.push_back(x);
        return points.size() - 1;
      }

      std::vector<Point<3>> points;

    private:
      double                                                         tolerance;
      std::map<std::array<long long, 3>, std::vector<unsigned int>> buckets;
    };

    // Joins the pieces every process found: segments (within cells) and
    // zero-length links between periodic images, both as 6 coordinates.
    std::vector<DefectLine>
    assemble_lines(const std::vector<double> &segments, const std::vector<double> &links, const double tolerance)
    {
      PointMerger merger(tolerance);
      struct Edge
      {
        unsigned int a, b;
        bool         link;
      };
      std::vector<Edge> edges;
      auto              add = [&](const std::vector<double> &coordinates, const bool link) {
        for (std::size_t i = 0; i + 6 <= coordinates.size(); i += 6)
          {
            const unsigned int a = merger.index(Point<3>(coordinates[i], coordinates[i + 1], coordinates[i + 2]));
            const unsigned int b =
              merger.index(Point<3>(coordinates[i + 3], coordinates[i + 4], coordinates[i + 5]));
            if (a != b || !link)
              edges.push_back({a, b, link});
          }
      };
      add(segments, false);
      add(links, true);
      const auto &x = merger.points;
      // Links are found from both sides of a periodic face: keep one.
      std::sort(edges.begin(), edges.end(), [](const Edge &e, const Edge &f) {
        return std::make_tuple(!e.link, std::min(e.a, e.b), std::max(e.a, e.b)) <
               std::make_tuple(!f.link, std::min(f.a, f.b), std::max(f.a, f.b));
      });
      edges.erase(std::unique(edges.begin(), edges.end(),
                              [](const Edge &e, const Edge &f) {
                                return e.link && f.link && std::min(e.a, e.b) == std::min(f.a, f.b) &&
                                       std::max(e.a, e.b) == std::max(f.a, f.b);
                              }),
                  edges.end());

      std::vector<unsigned int> parent(x.size());
      std::iota(parent.begin(), parent.end(), 0u);
      auto root = [&](unsigned int n) {
        while (parent[n] != n)
          n = parent[n] = parent[parent[n]];
        return n;
      };
      std::vector<std::vector<unsigned int>> incident(x.size());
      for (unsigned int e = 0; e < edges.size(); ++e)
        {
          parent[root(edges[e].a)] = root(edges[e].b);
          incident[edges[e].a].push_back(e);
          incident[edges[e].b].push_back(e);
        }
      std::map<unsigned int, unsigned int> line_of_root;
      std::vector<DefectLine>              lines;
      std::vector<std::vector<unsigned int>> nodes_of_line;
      for (unsigned int n = 0; n < x.size(); ++n)
        if (!incident[n].empty())
          {
            const auto [entry, is_new] = line_of_root.emplace(root(n), lines.size());
            if (is_new)
              {
                lines.emplace_back();
                nodes_of_line.emplace_back();
              }
            nodes_of_line[entry->second].push_back(n);
          }
      std::vector<bool> used(edges.size(), false);
      for (unsigned int l = 0; l < lines.size(); ++l)
        {
          DefectLine &line = lines[l];
          line.closed      = true;
          for (const unsigned int n : nodes_of_line[l])
            if (incident[n].size() % 2 == 1)
              line.closed = false;
          for (const unsigned int n : nodes_of_line[l])
            for (const unsigned int e : incident[n])
              if (!edges[e].link)
                line.length += 0.5 * x[edges[e].a].distance(x[edges[e].b]);
          // Walks along unused edges, starting at free ends first; a periodic
          // link ends the current piece, and the next one starts at the image.
          auto unused_edge = [&](const unsigned int n) -> std::optional<unsigned int> {
            for (const unsigned int e : incident[n])
              if (!used[e] && !edges[e].link)
                return e;
            for (const unsigned int e : incident[n])
              if (!used[e])
                return e;
            return std::nullopt;
          };
          std::vector<unsigned int> starts;
          for (const unsigned int n : nodes_of_line[l])
            if (incident[n].size() % 2 == 1)
              starts.push_back(n);
          starts.insert(starts.end(), nodes_of_line[l].begin(), nodes_of_line[l].end());
          for (const unsigned int start : starts)
            while (unused_edge(start))
              {
                std::vector<Point<3>> piece{x[start]};
                unsigned int          n = start;
                while (const auto e = unused_edge(n))
                  {
                    used[*e]               = true;
                    const unsigned int next = edges[*e].a == n ? edges[*e].b : edges[*e].a;
                    if (edges[*e].link)
                      {
                        if (piece.size() > 1)
                          line.pieces.push_back(piece);
                        piece.clear();
                      }
                    piece.push_back(x[next]);
                    n = next;
                  }
                if (piece.size() > 1)
                  line.pieces.push_back(piece);
              }
        }
      return lines;
    }

    // Pairs the piercing points of one cell into segments, nearest first (a cell
    // crossed by two lines has four). An odd point left over is a free end.
    void
    pair_points(std::vector<Point<3>> points, std::vector<double> &segments)
    {
      while (points.size() >= 2)
        {
          std::size_t best_i = 0, best_j = 1;
          for (std::size_t i = 0; i < points.size(); ++i)
            for (std::size_t j = i + 1; j < points.size(); ++j)
              if (points[i].distance(points[j]) < points[best_i].distance(points[best_j]))
                best_i = i, best_j = j;
          for (const std::size_t k : {best_i, best_j})
            for (unsigned int d = 0; d < 3; ++d)
              segments.push_back(points[k][d]);
          points.erase(points.begin() + best_j);
          points.erase(points.begin() + best_i);
        }
    }

    std::vector<double>
    gathered(const std::vector<double> &mine, const MPI_Comm communicator)
    {
      std::vector<double> all;
      for (const auto &part : Utilities::MPI::all_gather(communicator, mine))
        all.insert(all.end(), part.begin(), part.end());
      return all;
    }
  } // namespace

  template <int dim>
  Defects<dim>
  find_defects(const DoFHandler<dim> &dof_handler, const TrilinosWrappers::MPI::Vector &p, const bool trace_lines,
               const MPI_Comm communicator)
  {
    Defects<dim> defects;
    defects.core_cells.assign(dof_handler.get_triangulation().n_active_cells(), false);
    // The values of p at the vertices of a cell (2D) or face (3D), projected onto span(e1, e2).
    auto projected = [&](const auto &object, const Tensor<1, dim> &e1, const Tensor<1, dim> &e2,
                         bool &defined) {
      QuadValues q;
      defined = true;
      for (unsigned int v = 0; v < 4; ++v)
        {
          Tensor<1, dim> x;
          for (unsigned int c = 0; c < dim; ++c)
            x[c] = p[object->vertex_dof_index(v, c)];
          q[v][0] = x * e1;
          q[v][1] = x * e2;
          // 3D: where p is nearly normal to the face, its planar winding is not defined.
          if (dim == 3 && (q[v].norm() < 0.5 * x.norm() || x.norm() == 0))
            defined = false;
        }
      return q;
    };

    if constexpr (dim == 2)
      {
        std::vector<double> mine; // x, y, charge
        Tensor<1, dim>      e1, e2;
        e1[0] = e2[1] = 1;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              bool       defined;
              const auto q      = projected(cell, e1, e2, defined);
              const int  charge = defect_geometry::winding_number(q);
              const auto zero   = charge != 0 ? defect_geometry::bilinear_zero(q) : std::nullopt;
              if (!zero)
                continue;
              defects.core_cells[cell->active_cell_index()] = true;
              const double s = (*zero)[0], t = (*zero)[1];
              const Point<2> x((1 - s) * (1 - t) * cell->vertex(0) + s * (1 - t) * cell->vertex(1) +
                               (1 - s) * t * cell->vertex(2) + s * t * cell->vertex(3));
              mine.insert(mine.end(), {x[0], x[1], double(charge)});
            }
        const std::vector<double> all = gathered(mine, communicator);
        for (std::size_t i = 0; i + 3 <= all.size(); i += 3)
          defects.points.push_back({Point<2>(all[i], all[i + 1]), int(all[i + 2])});
      }
    else
      {
        std::vector<double> segments, links;
        double              pierced = 0, smallest_cell = std::numeric_limits<double>::max();
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              smallest_cell = std::min(smallest_cell, cell->minimum_vertex_distance());
              std::vector<Point<3>> crossings;
              for (const unsigned int f : cell->face_indices())
                {
                  const bool periodic = cell->has_periodic_neighbor(f);
                  const bool boundary = cell->at_boundary(f) && !periodic;
                  // The translation to the periodic image of this face.
                  Tensor<1, dim> shift;
                  if (periodic)
                    shift = cell->periodic_neighbor(f)->face(cell->periodic_neighbor_face_no(f))->center() -
                            cell->face(f)->center();
                  // The active faces this cell touches: the children where the neighbour is finer.
                  auto visit = [&](const auto &face) {
                    const Tensor<1, dim> t1 = face->vertex(1) - face->vertex(0), t2 = face->vertex(2) - face->vertex(0);
                    const Tensor<1, dim> n  = cross_product_3d(t1, t2);
                    const Tensor<1, dim> e1 = t1 / t1.norm();
                    const Tensor<1, dim> e2 = cross_product_3d(n, e1) / cross_product_3d(n, e1).norm();
                    bool                 defined;
                    const auto           q = projected(face, e1, e2, defined);
                    if (!defined || defect_geometry::winding_number(q) == 0)
                      return;
                    const auto zero = defect_geometry::bilinear_zero(q);
                    if (!zero)
                      return;
                    // Interior and periodic faces are seen from both sides.
                    pierced += boundary ? 1.0 : 0.5;
                    defects.core_cells[cell->active_cell_index()] = true;
                    if (!trace_lines)
                      return;
                    const Point<3> x = bilinear_point(face, *zero);
                    crossings.push_back(x);
                    if (periodic)
                      {
                        const Point<3> image = x + shift;
                        for (unsigned int d = 0; d < 3; ++d)
                          links.push_back(x[d]);
                        for (unsigned int d = 0; d < 3; ++d)
                          links.push_back(image[d]);
                      }
                  };
                  if (cell->face(f)->has_children())
                    for (unsigned int c = 0; c < cell->face(f)->n_children(); ++c)
                      visit(cell->face(f)->child(c));
                  else
                    visit(cell->face(f));
                }
              pair_points(crossings, segments);
            }
        defects.pierced_faces = Utilities::MPI::sum(pierced, communicator);
        if (trace_lines)
          defects.lines = assemble_lines(gathered(segments, communicator), gathered(links, communicator),
                                         1e-8 * Utilities::MPI::min(smallest_cell, communicator));
      }
    return defects;
  }

  void
  write_defects(const std::filesystem::path &file, const Defects<2> &defects, const double time)
  {
    write_file_atomically(file, [&](std::ostream &out) {
      out << "# point defects of the polarity at t = " << time << "\n# x y charge\n" << std::setprecision(12);
      for (const auto &d : defects.points)
        out << d.position[0] << ' ' << d.position[1] << ' ' << d.charge << '\n';
    });
  }

  void
  write_defects(const std::filesystem::path &file, const Defects<3> &defects, const double time)
  {
    std::size_t n_points = 0, n_pieces = 0;
    for (const auto &line : defects.lines)
      for (const auto &piece : line.pieces)
        n_points += piece.size(), ++n_pieces;
    write_file_atomically(file, [&](std::ostream &out) {
      out << std::setprecision(12) << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
          << "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
          << time << "</DataArray></FieldData>\n"
          << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << n_pieces
          << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points><DataArray type=\"Float64\" "
             "NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto &line : defects.lines)
        for (const auto &piece : line.pieces)
          for (const auto &x : piece)
            out << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
      out << "</DataArray></Points>\n<Lines><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      std::size_t next = 0;
      for (const auto &line : defects.lines)
        for (const auto &piece : line.pieces)
          {
            for (std::size_t k = 0; k < piece.size(); ++k)
              out << next++ << ' ';
            out << '\n';
          }
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      std::size_t offset = 0;
      for (const auto &line : defects.lines)
        for (const auto &piece : line.pieces)
          out << (offset += piece.size()) << ' ';
      out << "\n</DataArray></Lines>\n<CellData>\n";
      auto per_piece = [&](const std::string &type, const std::string &name, auto value) {
        out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
        for (unsigned int l = 0; l < defects.lines.size(); ++l)
          for (std::size_t k = 0; k < defects.lines[l].pieces.size(); ++k)
            out << value(l) << ' ';
        out << "\n</DataArray>\n";
      };
      per_piece("Int32", "line", [](const unsigned int l) { return l; });
      per_piece("Int32", "closed", [&](const unsigned int l) { return int(defects.lines[l].closed); });
      per_piece("Float64", "line_length", [&](const unsigned int l) { return defects.lines[l].length; });
      out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
    });
  }

  template struct Defects<2>;
  template struct Defects<3>;
  template Defects<2>
  find_defects(const DoFHandler<2> &, const TrilinosWrappers::MPI::Vector &, bool, MPI_Comm);
  template Defects<3>
  find_defects(const DoFHandler<3> &, const TrilinosWrappers::MPI::Vector &, bool, MPI_Comm);
} // namespace topofem
