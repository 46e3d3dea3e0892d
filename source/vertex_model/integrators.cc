#include <topofem/vertex_model/integrators.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace topofem::vertex_model
{
  namespace
  {
    // out = y + sum_j c_j k_j (over the first n stages)
    void
    combine(const State &y, const State *k, const double *c, unsigned int n, double dt, State &out)
    {
      out.x = y.x;
      out.p = y.p;
      for (unsigned int j = 0; j < n; ++j)
        {
          if (c[j] == 0)
            continue;
          const double s = dt * c[j];
          for (std::size_t m = 0; m < out.x.size(); ++m)
            out.x[m] += s * k[j].x[m];
          for (std::size_t a = 0; a < out.p.size(); ++a)
            out.p[a] += s * k[j].p[a];
        }
    }
  } // namespace

  StepResult
  ExplicitEuler::step(Dynamics &dynamics, State &state, const double dt)
  {
    dynamics.evaluate(state, rate);
    for (std::size_t m = 0; m < state.x.size(); ++m)
      state.x[m] += dt * rate.x[m];
    for (std::size_t a = 0; a < state.p.size(); ++a)
      state.p[a] += dt * rate.p[a];
    dynamics.project(state);
    return {dt, dt, 0};
  }

  DormandPrince::DormandPrince(const double tolerance, const double length_scale,
                               const double dt_min, const double dt_max)
    : tolerance(tolerance)
    , length_scale(length_scale)
    , dt_min(dt_min)
    , dt_max(dt_max)
  {}

  StepResult
  DormandPrince::step(Dynamics &dynamics, State &state, double dt)
  {
    static const double a[7][6] = {
      {0, 0, 0, 0, 0, 0},
      {1. / 5, 0, 0, 0, 0, 0},
      {3. / 40, 9. / 40, 0, 0, 0, 0},
      {44. / 45, -56. / 15, 32. / 9, 0, 0, 0},
      {19372. / 6561, -25360. / 2187, 64448. / 6561, -212. / 729, 0, 0},
      {9017. / 3168, -355. / 33, 46732. / 5247, 49. / 176, -5103. / 18656, 0},
      {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84}};
    static const double b5[7] = {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84, 0};
    // b5 - b4 (the embedded fourth-order weights)
    static const double e[7] = {71. / 57600, 0, -71. / 16695, 71. / 1920, -17253. / 339200,
                                22. / 525,   -1. / 40};

    dt = std::clamp(dt, dt_min, dt_max);
    StepResult result;
    dynamics.evaluate(state, k[0]);
    while (true)
      {
        for (unsigned int s = 1; s < 7; ++s)
          {
            combine(state, k, a[s], s, dt, stage);
            dynamics.evaluate(stage, k[s]);
          }
        // stage holds the fifth-order solution (a[6] = b5). Error estimate:
        double       sum = 0;
        const double sx = 1.0 / (tolerance * length_scale), sp = 1.0 / tolerance;
        for (std::size_t m = 0; m < state.x.size(); ++m)
          {
            Vec3 err;
            for (unsigned int j = 0; j < 7; ++j)
              err += (dt * e[j]) * k[j].x[m];
            sum += dot(err, err) * sx * sx;
          }
        for (std::size_t c = 0; c < state.p.size(); ++c)
          {
            Vec3 err;
            for (unsigned int j = 0; j < 7; ++j)
              err += (dt * e[j]) * k[j].p[c];
            sum += dot(err, err) * sp * sp;
          }
        const double err    = std::sqrt(sum / std::max<std::size_t>(1, state.x.size() + state.p.size()));
        const double factor = err > 0 ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0) : 5.0;
        // A step that folds a cell is rejected whatever its error estimate.
        const bool upright = dynamics.cells_upright(stage.x);
        if ((err <= 1.0 && upright) || dt <= dt_min)
          {
            (void)b5;
            state.x.swap(stage.x);
            state.p.swap(stage.p);
            dynamics.project(state);
            result.dt_taken = dt;
            result.dt_next  = std::clamp(dt * factor, dt_min, dt_max);
            return result;
          }
        ++result.rejected;
        dt = std::max(upright ? dt * factor : 0.25 * dt, dt_min);
        if (!std::isfinite(err))
          dt = std::max(0.2 * dt, dt_min);
      }
  }
} // namespace topofem::vertex_model
