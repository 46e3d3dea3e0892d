#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe.h>

#include <topofem/active_nematic/nematic_defects.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace topofem
{
  using namespace dealii;

  namespace
  {
    double
    wrapped(double angle)
    {
      while (angle > M_PI)
        angle -= 2 * M_PI;
      while (angle <= -M_PI)
        angle += 2 * M_PI;
      return angle;
    }
  } // namespace

  namespace
  {
    // The charge of the cell (0: no defect) and the vertex values of (q_1, q_2).
    double
    cell_charge(const DoFHandler<2>::active_cell_iterator &cell, const TrilinosWrappers::MPI::Vector &q,
                std::vector<types::global_dof_index> &dofs, double (&q1)[4], double (&q2)[4])
    {
      const FiniteElement<2> &fe = cell->get_fe();
      cell->get_dof_indices(dofs);
      for (unsigned int v = 0; v < 4; ++v)
        {
          q1[v] = q[dofs[fe.component_to_system_index(0, v)]];
          q2[v] = q[dofs[fe.component_to_system_index(1, v)]];
        }
      // Vertices in counter-clockwise order (deal.II numbers them lexicographically).
      const unsigned int loop[4] = {0, 1, 3, 2};
      double             winding = 0;
      for (unsigned int k = 0; k < 4; ++k)
        {
          const unsigned int a = loop[k], b = loop[(k + 1) % 4];
          winding += wrapped(std::atan2(q2[b], q1[b]) - std::atan2(q2[a], q1[a]));
        }
      return std::round(winding / (2 * M_PI)) / 2;
    }
  } // namespace

  std::vector<bool>
  nematic_defect_cells(const DoFHandler<2> &dof_handler, const TrilinosWrappers::MPI::Vector &q)
  {
    std::vector<bool>                    marked(dof_handler.get_triangulation().n_active_cells(), false);
    std::vector<types::global_dof_index> dofs(dof_handler.get_fe().n_dofs_per_cell());
    double                               q1[4], q2[4];
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        marked[cell->active_cell_index()] = cell_charge(cell, q, dofs, q1, q2) != 0;
    return marked;
  }

  std::vector<NematicDefectPoint>
  find_nematic_defects(const DoFHandler<2> &dof_handler, const TrilinosWrappers::MPI::Vector &q, const MPI_Comm communicator)
  {
    std::vector<types::global_dof_index> dofs(dof_handler.get_fe().n_dofs_per_cell());
    std::vector<double>                  local; // x, y, charge per defect
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          double       q1[4], q2[4];
          const double charge = cell_charge(cell, q, dofs, q1, q2);
          if (charge == 0)
            continue;
          // Newton for the zero of the bilinear interpolant in reference coordinates.
          auto interpolate = [&](const double *f, const double s, const double t) {
            return (1 - s) * (1 - t) * f[0] + s * (1 - t) * f[1] + (1 - s) * t * f[2] + s * t * f[3];
          };
          double s = 0.5, t = 0.5;
          bool   converged = false;
          for (unsigned int it = 0; it < 20; ++it)
            {
              const double r1 = interpolate(q1, s, t), r2 = interpolate(q2, s, t);
              const double a11 = (1 - t) * (q1[1] - q1[0]) + t * (q1[3] - q1[2]);
              const double a12 = (1 - s) * (q1[2] - q1[0]) + s * (q1[3] - q1[1]);
              const double a21 = (1 - t) * (q2[1] - q2[0]) + t * (q2[3] - q2[2]);
              const double a22 = (1 - s) * (q2[2] - q2[0]) + s * (q2[3] - q2[1]);
              const double det = a11 * a22 - a12 * a21;
              if (det == 0 || !std::isfinite(det))
                break;
              const double ds = (a22 * r1 - a12 * r2) / det, dt = (-a21 * r1 + a11 * r2) / det;
              s -= ds;
              t -= dt;
              if (std::abs(ds) + std::abs(dt) < 1e-12)
                {
                  converged = true;
                  break;
                }
            }
          if (!converged || s < -1e-6 || s > 1 + 1e-6 || t < -1e-6 || t > 1 + 1e-6)
            s = t = 0.5;
          Point<2> x;
          const double w[4] = {(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t};
          for (unsigned int v = 0; v < 4; ++v)
            x += w[v] * cell->vertex(v);
          local.insert(local.end(), {x[0], x[1], charge});
        }
    std::vector<NematicDefectPoint> all;
    for (const auto &part : Utilities::MPI::all_gather(communicator, local))
      for (std::size_t i = 0; i + 2 < part.size(); i += 3)
        all.push_back({part[i], part[i + 1], part[i + 2]});
    std::sort(all.begin(), all.end(), [](const auto &a, const auto &b) {
      return std::tie(a.x, a.y, a.charge) < std::tie(b.x, b.y, b.charge);
    });
    return all;
  }

  double
  periodic_distance(const double x1, const double y1, const double x2, const double y2,
                    const std::array<double, 2> &period)
  {
    double d[2] = {x2 - x1, y2 - y1};
    for (unsigned int k = 0; k < 2; ++k)
      if (period[k] > 0)
        d[k] -= period[k] * std::round(d[k] / period[k]);
    return std::hypot(d[0], d[1]);
  }

  void
  match_defects(std::vector<NematicDefectPoint> &current, const std::vector<NematicDefectPoint> &previous,
                const double dt, const double max_distance, const std::array<double, 2> &period)
  {
    for (auto &d : current)
      {
        const NematicDefectPoint *best     = nullptr;
        double                    distance = max_distance;
        for (const auto &p : previous)
          if (p.charge == d.charge)
            if (const double r = periodic_distance(p.x, p.y, d.x, d.y, period); r < distance)
              {
                distance = r;
                best     = &p;
              }
        d.vx = d.vy = 0;
        if (best && dt > 0)
          {
            double dx = d.x - best->x, dy = d.y - best->y;
            if (period[0] > 0)
              dx -= period[0] * std::round(dx / period[0]);
            if (period[1] > 0)
              dy -= period[1] * std::round(dy / period[1]);
            d.vx = dx / dt;
            d.vy = dy / dt;
          }
      }
  }
} // namespace topofem
