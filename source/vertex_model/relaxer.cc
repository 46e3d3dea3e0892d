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
      for (const unsigned int m : parameters.fixed_junctions)
        g[m] = Vec3{};
      return W;
    };
    auto max_norm = [](const std::vector<Vec3> &g) {
      double n = 0;
      for (const Vec3 &v : g)
        n = std::max(n, norm(v));
      return n;
    };

    // A trial iterate must not fold a cell, in the sense of W's area: with
    // the fan area every fan triangle keeps turning counter-clockwise about
    // the cell's outward direction (W has a kink where one turns over); with
    // the polygon area the vector area keeps pointing outward (non-convex
    // cells allowed; W is smooth there). Outward: the cell's centre on the
    // sphere, its current vector area otherwise.
    const bool   fan = mechanics.cell_area == CellArea::fan;
    CellGeometry current, next;
    auto         keeps_orientation = [&](const std::vector<Vec3> &y) {
      compute_geometry(network, y, next);
      for (unsigned int a = 0; a < network.n_cells; ++a)
        {
          const Vec3 &c  = next.centre[a];
          const Vec3  up = R > 0 ? c : current.vector_area[a];
          if (!fan)
            {
              if (dot(next.vector_area[a], up) <= 0)
                return false;
              continue;
            }
          for (unsigned int k = network.cell_start[a]; k < network.cell_start[a + 1]; ++k)
            {
              const unsigned int l = k + 1 == network.cell_start[a + 1] ? network.cell_start[a] : k + 1;
              if (dot(cross(y[network.corner_vertex[k]] - c, y[network.corner_vertex[l]] - c), up) <= 0)
                return false;
            }
        }
      return true;
    };

    auto dot_all = [](const std::vector<Vec3> &a, const std::vector<Vec3> &b) {
      double s = 0;
      for (std::size_t m = 0; m < a.size(); ++m)
        s += dot(a[m], b[m]);
      return s;
    };

    RelaxationResult  result;
    std::vector<Vec3> g, trial(x.size()), d(x.size()), g_previous;
    compute_geometry(network, x, current);
    double            W    = projected_gradient(x, g);
    double            step = parameters.initial_step; // gradient descent's adaptive step
    result.initial_energy  = W;
    const bool        lbfgs = parameters.method == RelaxationMethod::lbfgs;
    // L-BFGS memory: steps s_k, gradient changes y_k, 1/(y_k.s_k); newest last.
    std::vector<std::vector<Vec3>> S, Y;
    std::vector<double>            rho;
    std::vector<double>            alpha(parameters.lbfgs_memory);

    // d = -H g by the two-loop recursion, H0 = (s.y)/(y.y) I (the newest pair).
    auto lbfgs_direction = [&]() {
      for (std::size_t m = 0; m < g.size(); ++m)
        d[m] = -1.0 * g[m];
      for (std::size_t k = S.size(); k-- > 0;)
        {
          alpha[k] = rho[k] * dot_all(S[k], d);
          for (std::size_t m = 0; m < d.size(); ++m)
            d[m] -= alpha[k] * Y[k][m];
        }
      if (!S.empty())
        {
          const double h0 = 1.0 / (rho.back() * dot_all(Y.back(), Y.back()));
          for (Vec3 &v : d)
            v *= h0;
        }
      for (std::size_t k = 0; k < S.size(); ++k)
        {
          const double beta = rho[k] * dot_all(Y[k], d);
          for (std::size_t m = 0; m < d.size(); ++m)
            d[m] += (alpha[k] - beta) * S[k][m];
        }
      if (R > 0)
        for (std::size_t m = 0; m < d.size(); ++m)
          d[m] = tangential(d[m], normalized(x[m]));
    };

    result.stop = RelaxationStop::iterations;
    while (result.iterations < parameters.max_iterations)
      {
        result.gradient_norm = max_norm(g);
        if (result.gradient_norm < parameters.gradient_tolerance)
          {
            result.converged = true;
            result.stop      = RelaxationStop::converged;
            break;
          }
        const double g2        = dot_all(g, g);
        bool         quasi_newton = lbfgs && !S.empty();
        if (quasi_newton)
          {
            lbfgs_direction();
            if (!(dot_all(g, d) < -1e-12 * std::sqrt(g2 * dot_all(d, d))))
              quasi_newton = false; // not a descent direction
          }
        bool accepted = false, folded = false;
        for (unsigned int attempt = 0; attempt < 2 && !accepted; ++attempt)
          {
            if (!quasi_newton)
              for (std::size_t m = 0; m < g.size(); ++m)
                d[m] = -1.0 * g[m];
            const double slope = quasi_newton ? dot_all(g, d) : -g2;
            double       s     = quasi_newton ? 1.0 : step;
            while (s > 1e-300)
              {
                for (std::size_t m = 0; m < x.size(); ++m)
                  {
                    trial[m] = x[m] + s * d[m];
                    if (R > 0)
                      trial[m] = R * normalized(trial[m]);
                  }
                const double W_trial = work_function(network, trial, mechanics);
                if (W_trial <= W + 1e-4 * s * slope)
                  {
                    if (keeps_orientation(trial))
                      {
                        accepted = true;
                        break;
                      }
                    folded = true;
                  }
                s *= 0.5;
              }
            if (!quasi_newton)
              step = s;
            if (!accepted && quasi_newton)
              {
                // Fall back to the gradient, forgetting the curvature pairs.
                quasi_newton = false;
                S.clear(), Y.clear(), rho.clear();
              }
            else
              break;
          }
        if (!accepted)
          {
            // No descent possible at round-off level: a minimum to machine
            // precision, or a fold guard blocking every descent step.
            result.stop = folded ? RelaxationStop::folding : RelaxationStop::no_descent;
            break;
          }
        if (lbfgs)
          {
            g_previous = g;
            S.emplace_back(x.size());
            for (std::size_t m = 0; m < x.size(); ++m)
              S.back()[m] = trial[m] - x[m];
          }
        x.swap(trial);
        std::swap(current, next);
        W = projected_gradient(x, g);
        ++result.iterations;
        if (lbfgs)
          {
            Y.emplace_back(x.size());
            for (std::size_t m = 0; m < x.size(); ++m)
              Y.back()[m] = g[m] - g_previous[m];
            const double sy = dot_all(S.back(), Y.back());
            if (sy > 1e-14 * std::sqrt(dot_all(S.back(), S.back()) * dot_all(Y.back(), Y.back())))
              rho.push_back(1.0 / sy);
            else
              S.pop_back(), Y.pop_back(); // no positive curvature along the step: not kept
            if (S.size() > parameters.lbfgs_memory)
              S.erase(S.begin()), Y.erase(Y.begin()), rho.erase(rho.begin());
          }
        else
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
          {
            result.stop = RelaxationStop::short_bond;
            break;
          }
      }
    result.energy        = W;
    result.gradient_norm = max_norm(g);
    if (result.gradient_norm < parameters.gradient_tolerance)
      result.converged = true, result.stop = RelaxationStop::converged;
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
        total.stop          = round.stop;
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
