#include <topofem/vertex_model/analysis.h>
#include <topofem/vertex_model/envelope_ldlt.h>
#include <topofem/vertex_model/hessian.h>
#include <topofem/vertex_model/integrators.h>

// Eigen is header-only; included by path so that no target needs its directory.
#include <eigen3/Eigen/Geometry>
#include <eigen3/Eigen/LU>
#include <eigen3/Eigen/SVD>
#include <eigen3/Eigen/SparseCholesky>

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

    // The error norm of the adaptive integrators: RMS over junctions of
    // |e_x| / (tol l0) and over cells of |e_p| / tol.
    double
    error_norm(const State &e, const double tolerance, const double length_scale)
    {
      double       sum = 0;
      const double sx = 1.0 / (tolerance * length_scale), sp = 1.0 / tolerance;
      for (const Vec3 &v : e.x)
        sum += dot(v, v) * sx * sx;
      for (const Vec3 &v : e.p)
        sum += dot(v, v) * sp * sp;
      return std::sqrt(sum / std::max<std::size_t>(1, e.x.size() + e.p.size()));
    }
    // The rotation by the angle |omega| t about the axis omega.
    Eigen::Matrix3d
    rotation(const Vec3 &omega, const double t)
    {
      const double w = norm(omega);
      if (w * t == 0)
        return Eigen::Matrix3d::Identity();
      return Eigen::AngleAxisd(w * t, Eigen::Vector3d(omega.x, omega.y, omega.z) / w).toRotationMatrix();
    }

    Vec3
    apply(const Eigen::Matrix3d &R, const Vec3 &v)
    {
      const Eigen::Vector3d r = R * Eigen::Vector3d(v.x, v.y, v.z);
      return {r[0], r[1], r[2]};
    }

    // Turns a state by R: the junctions about `centre`, the polarity.
    void
    turn(const Eigen::Matrix3d &R, const Vec3 &centre, State &s)
    {
      for (Vec3 &x : s.x)
        x = centre + apply(R, x - centre);
      for (Vec3 &p : s.p)
        p = apply(R, p);
    }

    // The rate seen in the frame turning at Omega about c: minus Omega x (x - c)
    // for the junctions, minus Omega x p for the polarity.
    void
    subtract_rotation(const State &state, const Vec3 &omega, const Vec3 &c, State &rate)
    {
      for (std::size_t m = 0; m < rate.x.size(); ++m)
        rate.x[m] -= cross(omega, state.x[m] - c);
      for (std::size_t a = 0; a < rate.p.size(); ++a)
        rate.p[a] -= cross(omega, state.p[a]);
    }
  } // namespace

  void
  Integrator::keep_dense_output(const State &start, const State &start_rate, const State &end, const double h,
                                const Vec3 &omega, const Vec3 &centre)
  {
    dense_omega      = omega;
    dense_centre     = centre;
    dense_start      = start;
    dense_rate.x     = start_rate.x;
    dense_rate.p     = start_rate.p;
    dense_end        = end;
    dense_h          = h;
    has_dense_output = true;
  }

  bool
  Integrator::interpolate(const Dynamics &dynamics, const double theta, State &out) const
  {
    if (!has_dense_output)
      return false;
    const double a = theta * dense_h, b = theta * theta;
    auto blend = [&](const std::vector<Vec3> &y0, const std::vector<Vec3> &k, const std::vector<Vec3> &y1,
                     std::vector<Vec3> &y) {
      y.resize(y0.size());
      for (std::size_t i = 0; i < y0.size(); ++i)
        y[i] = y0[i] + a * k[i] + b * (y1[i] - y0[i] - dense_h * k[i]);
    };
    blend(dense_start.x, dense_rate.x, dense_end.x, out.x);
    blend(dense_start.p, dense_rate.p, dense_end.p, out.p);
    dynamics.project(out);
    if (norm(dense_omega) > 0)
      turn(rotation(dense_omega, a), dense_centre, out);
    return true;
  }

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
        error.x.assign(state.x.size(), Vec3{});
        error.p.assign(state.p.size(), Vec3{});
        for (unsigned int j = 0; j < 7; ++j)
          {
            for (std::size_t m = 0; m < state.x.size(); ++m)
              error.x[m] += (dt * e[j]) * k[j].x[m];
            for (std::size_t c = 0; c < state.p.size(); ++c)
              error.p[c] += (dt * e[j]) * k[j].p[c];
          }
        const double err = error_norm(error, tolerance, length_scale);
        const double factor = err > 0 ? std::clamp(0.9 * std::pow(err, -0.2), 0.2, 5.0) : 5.0;
        // A step that folds a cell is rejected whatever its error estimate.
        const bool upright = dynamics.cells_upright(stage.x);
        if ((err <= 1.0 && upright) || dt <= dt_min)
          {
            (void)b5;
            state.x.swap(stage.x);
            state.p.swap(stage.p);
            dynamics.project(state);
            keep_dense_output(stage, k[0], state, dt); // stage holds y_n now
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

  struct Rosenbrock::Factorisation
  {
    using Matrix = Eigen::SparseMatrix<double>;
    Matrix                                   matrix;
    // The envelope factorisation for small systems, the general sparse one
    // (AMD ordering) for large ones (envelope_ldlt.h).
    EnvelopeLDLT                             envelope;
    bool                                     use_envelope = false;
    Eigen::SimplicialLDLT<Matrix>            ldlt;
    std::vector<HessianEntry>                entries;
    std::vector<int>                         entry_place, diagonal_place; // in matrix.valuePtr()
    std::vector<unsigned int>                corner_vertex; // the network factorised (pattern)
    std::vector<Vec3>                        x;             // positions at the factorisation
    double                                   h     = 0;     // step at the factorisation
    bool                                     valid = false;
    Eigen::VectorXd                          rhs, solution;
    std::vector<JunctionBasis>               bases; // at the factorised positions
    std::vector<Vec3>                        normal_part;

    Eigen::Matrix3d                          Q = Eigen::Matrix3d::Identity(); // rotation since

    // The rigid motion that best maps the factorised positions onto y
    // (Kabsch: Q = polar factor of sum (y - cy)(x - cx)^T; about the origin
    // on the sphere, about the centroids otherwise). Returns the largest
    // remaining deformation max |y - cy - Q (x - cx)|.
    double
    fit_rotation(const std::vector<Vec3> &y, const bool about_origin)
    {
      Vec3 cx, cy;
      if (!about_origin)
        {
          for (std::size_t m = 0; m < y.size(); ++m)
            cx += x[m], cy += y[m];
          cx *= 1.0 / y.size();
          cy *= 1.0 / y.size();
        }
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      for (std::size_t m = 0; m < y.size(); ++m)
        {
          const Vec3 a = y[m] - cy, b = x[m] - cx;
          S += Eigen::Vector3d(a.x, a.y, a.z) * Eigen::Vector3d(b.x, b.y, b.z).transpose();
        }
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d                   D = Eigen::Matrix3d::Identity();
      D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
      Q       = svd.matrixU() * D * svd.matrixV().transpose();
      double worst = 0;
      for (std::size_t m = 0; m < y.size(); ++m)
        {
          worst = std::max(worst, norm(y[m] - cy - apply(Q, x[m] - cx)));
        }
      return worst;
    }

    // out = Q M^{-1} Q^T in per junction: the factorised matrix carried by the
    // rigid motion since (W is invariant under it, so H~ transforms so). M is
    // the identity along the normals (on the sphere), I + c H~ in the bases.
    void
    solve(const std::vector<Vec3> &in, std::vector<Vec3> &out)
    {
      const unsigned int d = bases.empty() ? 3 : bases[0].dimension;
      rhs.resize(d * in.size());
      normal_part.resize(in.size());
      const Eigen::Matrix3d Qt = Q.transpose();
      for (std::size_t m = 0; m < in.size(); ++m)
        {
          const Vec3 v = apply(Qt, in[m]);
          for (unsigned int a = 0; a < d; ++a)
            rhs[d * m + a] = dot(bases[m].axis[a], v);
          normal_part[m] = d == 2 ? dot(bases[m].axis[2], v) * bases[m].axis[2] : Vec3{};
        }
      if (use_envelope)
        envelope.solve(rhs, solution);
      else
        solution = ldlt.solve(rhs);
      out.resize(in.size());
      for (std::size_t m = 0; m < in.size(); ++m)
        {
          Vec3 v = normal_part[m];
          for (unsigned int a = 0; a < d; ++a)
            v += solution[d * m + a] * bases[m].axis[a];
          out[m] = apply(Q, v);
        }
    }
  };

  namespace
  {
    constexpr double ros2_gamma = 1.0 + 0.70710678118654752440;
    constexpr double refactor_growth_factor = 5; // the step controller's largest growth
    // Above ~1e8 multiply-adds (about 1000 cells on a sphere) the general
    // sparse factorisation is faster (measured at 200, 1000 and 3000 cells).
    constexpr double envelope_flop_limit = 1e8;
  }

  Rosenbrock::Rosenbrock(const double tolerance, const double length_scale, const double dt_min,
                         const double dt_max, const bool rotating_frame)
    : tolerance(tolerance)
    , length_scale(length_scale)
    , dt_min(dt_min)
    , dt_max(dt_max)
    , rotating_frame(rotating_frame)
    , factor(std::make_unique<Factorisation>())
  {}

  Rosenbrock::~Rosenbrock() = default;

  void
  Rosenbrock::factorise(Dynamics &dynamics, const State &state, const double h)
  {
    Factorisation &F   = *factor;
    const Network &net = dynamics.network();
    F.entries.clear();
    tangent_bases(state.x, dynamics.active().sphere_constraint, F.bases);
    gauss_newton_hessian(net, state.x, dynamics.mechanics(), F.bases,
                         ros2_gamma * h / dynamics.active().friction, F.entries);
    const unsigned int n = (dynamics.active().sphere_constraint ? 2 : 3) * net.n_vertices;
    // I + the lower triangle of H~ (SimplicialLDLT reads it). For the network
    // of the last factorisation the entries come in the same order, so their
    // places in the matrix are kept and the values summed in directly.
    const bool same_pattern = F.valid && F.corner_vertex == net.corner_vertex &&
                              F.entry_place.size() == F.entries.size() && F.matrix.rows() == n;
    if (same_pattern)
      {
        double *values = F.matrix.valuePtr();
        std::fill(values, values + F.matrix.nonZeros(), 0.0);
        for (const int d : F.diagonal_place)
          values[d] = 1.0;
        for (std::size_t k = 0; k < F.entries.size(); ++k)
          values[F.entry_place[k]] += F.entries[k].value;
      }
    else
      {
        std::vector<Eigen::Triplet<double>> triplets; // once per network
        triplets.reserve(F.entries.size() + n);
        for (unsigned int i = 0; i < n; ++i)
          triplets.emplace_back(i, i, 1.0);
        for (const HessianEntry &e : F.entries)
          triplets.emplace_back(e.row, e.column, e.value);
        F.matrix.resize(n, n);
        F.matrix.setFromTriplets(triplets.begin(), triplets.end());
        F.matrix.makeCompressed();
        auto place = [&](const unsigned int row, const unsigned int column) {
          const int *begin = F.matrix.innerIndexPtr() + F.matrix.outerIndexPtr()[column],
                    *end   = F.matrix.innerIndexPtr() + F.matrix.outerIndexPtr()[column + 1];
          return static_cast<int>(std::lower_bound(begin, end, static_cast<int>(row)) - F.matrix.innerIndexPtr());
        };
        F.diagonal_place.resize(n);
        for (unsigned int i = 0; i < n; ++i)
          F.diagonal_place[i] = place(i, i);
        F.entry_place.resize(F.entries.size());
        for (std::size_t k = 0; k < F.entries.size(); ++k)
          F.entry_place[k] = place(F.entries[k].row, F.entries[k].column);
        F.envelope.analyze(F.matrix);
        F.use_envelope = F.envelope.flops() <= envelope_flop_limit;
        if (!F.use_envelope)
          F.ldlt.analyzePattern(F.matrix);
      }
    bool factorised;
    if (F.use_envelope)
      factorised = F.envelope.factorize(F.matrix);
    else
      {
        F.ldlt.factorize(F.matrix);
        factorised = F.ldlt.info() == Eigen::Success;
      }
    if (!factorised)
      throw std::runtime_error("Rosenbrock: the factorisation of I + gamma h H/xi failed");
    F.corner_vertex = net.corner_vertex;
    F.x             = state.x;
    F.h             = h;
    F.Q             = Eigen::Matrix3d::Identity();
    F.valid         = true;
    ++factorisations;
  }

  bool
  Rosenbrock::factorisation(const Network &network, std::vector<Vec3> &positions, double &step) const
  {
    if (!factor->valid || factor->corner_vertex != network.corner_vertex)
      return false;
    positions = factor->x;
    step      = factor->h;
    return true;
  }

  void
  Rosenbrock::restore_factorisation(Dynamics &dynamics, const std::vector<Vec3> &positions, const double step,
                                    const unsigned long count)
  {
    factor->valid = false;
    if (!positions.empty())
      {
        State at;
        at.x = positions;
        factorise(dynamics, at, step);
      }
    factorisations = count;
  }

  StepResult
  Rosenbrock::step(Dynamics &dynamics, State &state, double dt)
  {
    Factorisation &F = *factor;
    dt               = std::clamp(dt, dt_min, dt_max);
    StepResult result;
    dynamics.evaluate(state, f0);
    Vec3 omega, centre;
    if (rotating_frame)
      {
        if (!dynamics.active().sphere_constraint)
          {
            for (const Vec3 &x : state.x)
              centre += x;
            centre *= 1.0 / std::max<std::size_t>(1, state.x.size());
          }
        omega = rigid_rotation(state.x, f0.x, centre);
        subtract_rotation(state, omega, centre, f0);
      }
    bool stale = false;
    while (true)
      {
        // The factorisation is usable if it is of this network; it is kept for
        // steps in [h_f/5, h_f], else redone (and after a rejection, or when
        // the tissue has deformed, not just turned, by 0.1 sqrt(A0) since).
        const bool usable = F.valid && F.corner_vertex == dynamics.network().corner_vertex &&
                            F.x.size() == state.x.size();
        const bool grown  = usable && dt > F.h * (1 + 1e-9);
        bool       refactor = stale || !usable || grown || dt < F.h / refactor_growth_factor * (1 - 1e-9);
        if (!refactor)
          refactor = F.fit_rotation(state.x, dynamics.active().sphere_constraint) > 0.1 * length_scale;
        if (refactor)
          {
            // A growing step is expected to go on growing: it is factorised at
            // r h, r = h/h_f its growth since the last factorisation (at most
            // the controller's largest factor, 5; 5 for the first step), so
            // J_eff = (h_f/h) J <= 5 J (still second order) and steady growth
            // costs one factorisation per two steps, not one per step. This
            // depends only on the step and the factorisation, which a
            // checkpoint keeps, so a resumed run refactorises alike.
            const double growth = stale ? 1. :
                                  !usable ? refactor_growth_factor :
                                  grown   ? std::min(dt / F.h, refactor_growth_factor) :
                                            1.;
            factorise(dynamics, state, std::min(growth * dt, dt_max));
          }
        stale = false;

        F.solve(f0.x, k1.x);
        k1.p = f0.p;
        stage.x.resize(state.x.size());
        stage.p.resize(state.p.size());
        for (std::size_t m = 0; m < state.x.size(); ++m)
          stage.x[m] = state.x[m] + dt * k1.x[m];
        for (std::size_t a = 0; a < state.p.size(); ++a)
          stage.p[a] = state.p[a] + dt * k1.p[a];
        dynamics.project(stage);
        dynamics.evaluate(stage, f1);
        if (rotating_frame)
          subtract_rotation(stage, omega, centre, f1);
        for (std::size_t m = 0; m < f1.x.size(); ++m)
          f1.x[m] -= 2.0 * k1.x[m];
        F.solve(f1.x, k2.x);
        k2.p.resize(state.p.size());
        for (std::size_t a = 0; a < state.p.size(); ++a)
          k2.p[a] = f1.p[a] - 2.0 * k1.p[a];

        // Solution and error estimate h (k1 + k2)/2 (against y_n + h k1).
        for (std::size_t m = 0; m < state.x.size(); ++m)
          {
            stage.x[m] = state.x[m] + (1.5 * dt) * k1.x[m] + (0.5 * dt) * k2.x[m];
            k2.x[m]    = (0.5 * dt) * (k1.x[m] + k2.x[m]);
          }
        for (std::size_t a = 0; a < state.p.size(); ++a)
          {
            stage.p[a] = state.p[a] + (1.5 * dt) * k1.p[a] + (0.5 * dt) * k2.p[a];
            k2.p[a]    = (0.5 * dt) * (k1.p[a] + k2.p[a]);
          }
        const double err    = error_norm(k2, tolerance, length_scale);
        const double factor = err > 0 ? std::clamp(0.9 / std::sqrt(err), 0.2, 5.0) : 5.0;
        const bool   upright = std::isfinite(err) && dynamics.cells_upright(stage.x);
        if ((err <= 1.0 && upright) || dt <= dt_min)
          {
            dynamics.project(stage);
            keep_dense_output(state, k1, stage, dt, omega, centre);
            state.x.swap(stage.x);
            state.p.swap(stage.p);
            if (rotating_frame)
              turn(rotation(omega, dt), centre, state);
            result.dt_taken = dt;
            // Small increases are not taken: they would cost a factorisation.
            result.dt_next = std::clamp(factor < 1.25 && factor >= 1 ? dt : dt * factor, dt_min, dt_max);
            return result;
          }
        ++result.rejected;
        stale = true;
        dt    = std::max(upright ? dt * std::min(factor, 0.9) : 0.25 * dt, dt_min);
      }
  }
} // namespace topofem::vertex_model
