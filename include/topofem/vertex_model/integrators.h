#pragma once
// Time integrators for the vertex model's overdamped dynamics (dynamics.h).
// Each step ends with Dynamics::project() (junctions back on the sphere, unit
// tangent polarity): a projection method on the constraint manifold. The
// rotational noise is applied by the caller after each accepted step
// (operator splitting), so the integrators are deterministic.

#include <topofem/vertex_model/dynamics.h>

#include <memory>
#include <string>

namespace topofem::vertex_model
{
  struct StepResult
  {
    double       dt_taken = 0; // the accepted step
    double       dt_next  = 0; // proposal for the next step
    unsigned int rejected = 0; // rejected attempts before acceptance
  };

  class Integrator
  {
  public:
    virtual ~Integrator() = default;
    // Advances `state` by one accepted step, starting with the trial step dt.
    virtual StepResult
    step(Dynamics &dynamics, State &state, double dt) = 0;

    // Dense output inside the last accepted step (theta in [0, 1] of it), from
    // its start y_n, end y_{n+1} and initial rate k:
    //   y(theta) = P(y_n + theta h k + theta^2 (y_{n+1} - y_n - h k)),
    // exact at both ends, second order (the order of ROS2). Returns false if
    // the integrator keeps none (explicit Euler).
    bool
    interpolate(const Dynamics &dynamics, double theta, State &out) const;

  protected:
    // Called by the adaptive integrators at the end of an accepted step. With
    // a rotating frame (Rosenbrock), `start_rate` and `end` are in the frame
    // that turns at `omega` about `centre` from the step's start, and the
    // interpolant is turned back by exp(theta h omega^).
    void
    keep_dense_output(const State &start, const State &start_rate, const State &end, double h,
                      const Vec3 &omega = Vec3{}, const Vec3 &centre = Vec3{});

  private:
    bool  has_dense_output = false;
    State dense_start, dense_rate, dense_end;
    double dense_h = 0;
    Vec3   dense_omega, dense_centre;
  };

  // y_{n+1} = P(y_n + dt f(y_n)); first order, TopoSPAM's scheme. dt is fixed.
  class ExplicitEuler : public Integrator
  {
  public:
    StepResult
    step(Dynamics &dynamics, State &state, double dt) override;

  private:
    State rate;
  };

  // Dormand–Prince 5(4) with embedded error estimate and step-size control:
  // the error of a step is the RMS over junctions of |e_x| / (tol l0) and over
  // cells of |e_p| / tol (l0 = sqrt(A0)); a step with error > 1 is rejected,
  // dt <- dt min(5, max(0.2, 0.9 err^(-1/5))), bounded by [dt_min, dt_max].
  // A step that would fold a cell (Dynamics::cells_upright) is rejected too.
  class DormandPrince : public Integrator
  {
  public:
    DormandPrince(double tolerance, double length_scale, double dt_min, double dt_max);
    StepResult
    step(Dynamics &dynamics, State &state, double dt) override;

  private:
    double tolerance, length_scale, dt_min, dt_max;
    State  k[7], stage, error;
  };

  // Linearly implicit Rosenbrock (W-)method ROS2 (Verwer, Spee, Blom,
  // Hundsdorfer 1999), gamma = 1 + 1/sqrt(2):
  //   (I - gamma h J) k1 = f(y_n)
  //   (I - gamma h J) k2 = f(y_n + h k1) - 2 k1
  //   y_{n+1} = P(y_n + 3/2 h k1 + 1/2 h k2),  error estimate h (k1 + k2)/2
  // It is second order for ANY matrix J and L-stable for the exact Jacobian.
  // Here J is the stiff part only: -(1/xi) H~ for the junctions (hessian.h,
  // projected on the sphere; the traction and the polarity are explicit, J = 0
  // on the polarity, where the scheme is Heun's). Because any J keeps the
  // order, the factorisation of M = I + (gamma h_f/xi) H~ (sparse Cholesky) is
  // kept over many steps (a step h uses J_eff = (h_f/h) J), carried along by
  // the rigid motion of the tissue since the factorisation (Kabsch fit Q;
  // H~(Q X) = Q H~(X) Q^T, so M^{-1} is applied as Q M_f^{-1} Q^T): it is
  // redone when the network changes (T1, T2), when h exceeds h_f or falls
  // below h_f/4, when a junction has moved by more than 0.1 sqrt(A0) from the
  // rigidly moved factorised positions, or after a rejected step. Step
  // control as Dormand–Prince (same error norm), exponent 1/2; a step that
  // folds a cell is rejected.
  //
  // With `rotating_frame`, each step is taken in the frame turning at the
  // tissue's least-squares angular velocity Omega_n of f(y_n) (about the
  // origin on the sphere, about the junctions' centroid otherwise): there
  // the equations are z' = f(z) - Omega_n x (z - c) for the junctions and
  // p' = f_p(z) - Omega_n x p, autonomous because f is equivariant under
  // rotations (W is invariant, traction and polarity turn with the tissue).
  // ROS2 advances z, and y_{n+1} = exp(h Omega_n^) z_{n+1}: the rigid
  // rotation is exact, so it neither limits the step through the error
  // estimate nor carries a phase error, and the step is set by the tissue's
  // deformation and the polarity alone. Still second order (a change of
  // variables per step).
  class Rosenbrock : public Integrator
  {
  public:
    Rosenbrock(double tolerance, double length_scale, double dt_min, double dt_max, bool rotating_frame);
    ~Rosenbrock() override;
    StepResult
    step(Dynamics &dynamics, State &state, double dt) override;

    // Number of matrix factorisations so far.
    unsigned long
    n_factorisations() const
    {
      return factorisations;
    }

    // For checkpoints: the positions and the step of the factorisation in use
    // (returns false if there is none, or it is of another network than
    // `network`: the next step refactorises anyway). The factorisation is a
    // function of the network, these positions and this step only, so
    // restore_factorisation() rebuilds it with the same numbers, and a resumed
    // run refactorises at the same steps as the uninterrupted one.
    bool
    factorisation(const Network &network, std::vector<Vec3> &positions, double &step) const;

    // Rebuilds the factorisation at `positions` and `step` (none if `positions`
    // is empty) for the dynamics' network; sets the factorisation count.
    void
    restore_factorisation(Dynamics &dynamics, const std::vector<Vec3> &positions, double step,
                          unsigned long count);

  private:
    struct Factorisation;
    void
    factorise(Dynamics &dynamics, const State &state, double dt);

    double                         tolerance, length_scale, dt_min, dt_max;
    bool                           rotating_frame;
    std::unique_ptr<Factorisation> factor;
    State                          f0, f1, k1, k2, stage;
    unsigned long                  factorisations = 0;
  };
} // namespace topofem::vertex_model
