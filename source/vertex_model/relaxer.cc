#include <topofem/vertex_model/relaxer.h>

#include <algorithm>
#include <cmath>

namespace topofem::vertex_model
{
  RelaxationResult
  relax(const Network                                          &network,
        std::vector<Vec3>                                      &x,
        const MechanicalParameters                             &mechanics,
        const RelaxationParameters                             &parameters,
        const std::function<void(unsigned int, double, double)> &monitor)
  {
    const double R = parameters.sphere_radius;
    auto projected_gradient = [&](const std::vector<Vec3> &y, std::vector<Vec3> &g) {
      const double W = work_function(network, y, mechanics, &g);
      if (R > 0)
        for (std::size_t m = 0; m < y.size(); ++m)
          g[m] = tangential(g[m], normalized(y[m]));
      return W;
    };
    auto max_norm = [](const std::vector<Vec3> &g) {
      double n = 0;
      for (const Vec3 &v : g)
        n = std::max(n, norm(v));
      return n;
    };

    // A trial iterate must not fold a cell: every fan triangle keeps turning
    // counter-clockwise about the cell's outward direction (its centre on the
    // sphere, its current vector area otherwise). W uses unsigned triangle
    // areas, so without this guard a descent step could fold a small cell.
    CellGeometry current, next;
    auto         keeps_orientation = [&](const std::vector<Vec3> &y) {
      compute_geometry(network, y, next);
      for (unsigned int a = 0; a < network.n_cells; ++a)
        {
          const Vec3 &c  = next.centre[a];
          const Vec3  up = R > 0 ? c : current.vector_area[a];
          for (unsigned int k = network.cell_start[a]; k < network.cell_start[a + 1]; ++k)
            {
              const unsigned int l = k + 1 == network.cell_start[a + 1] ? network.cell_start[a] : k + 1;
              if (dot(cross(y[network.corner_vertex[k]] - c, y[network.corner_vertex[l]] - c), up) <= 0)
                return false;
            }
        }
      return true;
    };

    RelaxationResult  result;
    std::vector<Vec3> g, trial(x.size()), g_trial;
    compute_geometry(network, x, current);
    double            W    = projected_gradient(x, g);
    double            step = parameters.initial_step;
    result.initial_energy  = W;
    while (result.iterations < parameters.max_iterations)
      {
        result.gradient_norm = max_norm(g);
        if (result.gradient_norm < parameters.gradient_tolerance)
          {
            result.converged = true;
            break;
          }
        double g2 = 0;
        for (const Vec3 &v : g)
          g2 += dot(v, v);
        bool accepted = false;
        while (step > 1e-300)
          {
            for (std::size_t m = 0; m < x.size(); ++m)
              {
                trial[m] = x[m] - step * g[m];
                if (R > 0)
                  trial[m] = R * normalized(trial[m]);
              }
            const double W_trial = work_function(network, trial, mechanics);
            if (W_trial <= W - 1e-4 * step * g2 && keeps_orientation(trial))
              {
                accepted = true;
                break;
              }
            step *= 0.5;
          }
        if (!accepted)
          break; // no descent possible at round-off level: a minimum to machine precision
        x.swap(trial);
        std::swap(current, next);
        W = projected_gradient(x, g);
        ++result.iterations;
        step *= 1.5;
        if (monitor)
          monitor(result.iterations, W, max_norm(g));
        if (parameters.bond_cutoff > 0)
          for (const auto &b : network.bonds)
            if (norm(x[b.v1] - x[b.v0]) < parameters.bond_cutoff)
              result.short_bond = true;
        if (parameters.t2_area > 0 && needs_t2(network, x, T2Parameters{parameters.t2_area}))
          result.short_bond = true;
        if (result.short_bond)
          break;
      }
    result.energy        = W;
    result.gradient_norm = max_norm(g);
    if (result.gradient_norm < parameters.gradient_tolerance)
      result.converged = true;
    return result;
  }
} // namespace topofem::vertex_model

namespace topofem::vertex_model
{
  RelaxationResult
  relax_tissue(Tissue                                                 &tissue,
               const MechanicalParameters                             &mechanics,
               const RelaxationParameters                             &parameters,
               const T1Parameters                                     *t1,
               const std::function<void(unsigned int, double, double)> &monitor)
  {
    RelaxationParameters rp = parameters;
    rp.bond_cutoff          = t1 ? t1->cutoff : 0.;
    rp.t2_area              = parameters.t2_area;
    RelaxationResult  total;
    unsigned int      done = 0;
    std::vector<Vec3> x    = tissue.positions();
    Network           net  = tissue.network();
    while (true)
      {
        rp.max_iterations = parameters.max_iterations - done;
        const RelaxationResult round =
          relax(net, x, mechanics, rp, [&](unsigned int it, double W, double gmax) {
            if (monitor)
              monitor(done + it, W, gmax);
          });
        if (done == 0)
          total.initial_energy = round.initial_energy;
        done += round.iterations;
        total.iterations    = done;
        total.energy        = round.energy;
        total.gradient_norm = round.gradient_norm;
        total.converged     = round.converged;
        tissue.set_positions(x);
        if (!round.short_bond || done >= parameters.max_iterations)
          break;
        const unsigned int n = t1 ? perform_t1_transitions(tissue, *t1, parameters.sphere_radius) : 0;
        const unsigned int n2 =
          rp.t2_area > 0 ? perform_t2_transitions(tissue, T2Parameters{rp.t2_area}, parameters.sphere_radius) : 0;
        if (n + n2 == 0)
          {
            // The short bonds (small triangles) cannot be exchanged (removed): relax without stopping.
            rp.bond_cutoff = 0;
            rp.t2_area     = 0;
          }
        total.t1_transitions += n;
        total.t2_transitions += n2;
        x   = tissue.positions();
        net = tissue.network();
      }
    return total;
  }
} // namespace topofem::vertex_model
