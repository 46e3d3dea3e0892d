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
    State  k[7], stage;
  };
} // namespace topofem::vertex_model
