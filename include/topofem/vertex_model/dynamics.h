#pragma once
// Overdamped active dynamics of the vertex model (physics.md §2):
//
//   xi v_m = f_m - dW/dX_m + f_n n_m                  (junctions)
//   f_m    = F sum_{cells a at m} d_a / M_a           (traction; d_a = p_a by default)
//   Dp_a/Dt = gamma_p <p>_a + nu_v v_a/|v_a| + sqrt(2 Dr) eta s_perp + mu p_a + p_n n_a
//
// With the sphere constraint the normal force f_n removes the normal part of the
// force (v_m tangent to the sphere through X_m); without it the junctions move
// freely and a lumen term in W (work_function.h) may hold the volume.
//
// Co-rotation: D/Dt is the rate relative to the cell's own motion. Each cell's
// rigid angular velocity omega_a is fitted (least squares) to its junctions'
// velocities relative to its centre; p is carried by that rotation:
//   dp/dt = (omega.n) n x p - (p . dn/dt) n + [tangent, perpendicular to p](gamma_p <p> + ...)
// with dn/dt = omega x n. The first term is the spin about the normal, the second
// parallel transport along the normal's path; for a rigid rotation of the whole
// tissue dp/dt = Omega x p exactly. The multipliers mu and p_n are realised by
// projecting the alignment terms and, after each step, by project() (|p| = 1,
// p tangent). The noise is a separate, seeded step (apply_noise).

#include <topofem/vertex_model/tissue.h>
#include <topofem/vertex_model/work_function.h>

#include <random>
#include <vector>

namespace topofem::vertex_model
{
  enum class TractionCoupling
  {
    polarity,   // d_a = p_a
    velocity,   // d_a = direction of the cell's velocity (from the previous evaluation)
    elongation  // d_a = long axis of the cell's shape, oriented along p_a
  };

  struct ActiveParameters
  {
    double           traction          = 0.0; // F
    TractionCoupling coupling          = TractionCoupling::polarity;
    double           friction          = 1.0; // xi
    double           alignment_rate    = 0.0; // gamma_p
    double           velocity_alignment_rate = 0.0; // nu_v
    double           rotational_diffusion    = 0.0; // Dr
    bool             sphere_constraint = true;
    double           sphere_radius     = 1.0; // R, if constrained
    bool             dynamic_polarity  = true; // false: p stays as initialised (no co-rotation)
  };

  // The state that the integrators advance: junction positions and cell polarities.
  struct State
  {
    std::vector<Vec3> x, p;
  };

  class Dynamics
  {
  public:
    Dynamics(const MechanicalParameters &mechanics, const ActiveParameters &active);

    // Must be called after every topology change.
    void
    set_network(const Network &network);
    const Network &
    network() const
    {
      return net;
    }
    const MechanicalParameters &
    mechanics() const
    {
      return mech;
    }
    const ActiveParameters &
    active() const
    {
      return act;
    }

    // rate.x = junction velocities, rate.p = dp/dt, at `state`.
    void
    evaluate(const State &state, State &rate);

    // The polarity part of evaluate(): dp/dt for the junction velocities v
    // (co-rotation with each cell, alignment), using the geometry g of s.x.
    void
    polarity_rate(const State &s, const std::vector<Vec3> &v, const CellGeometry &g,
                  std::vector<Vec3> &dp_dt);

    // Puts a state back on the constraints: junctions on the sphere (if
    // constrained), polarities of unit length and tangent to their cell.
    void
    project(State &state) const;

    // True if no cell is inverted at positions x: each cell's vector area
    // points along its centre (sphere); the criterion of
    // Tissue::check_invariants. Non-convex cells are allowed.
    bool
    cells_upright(const std::vector<Vec3> &x) const;

    // Rotates each p_a about its cell normal by sqrt(2 Dr dt) N(0,1), cells in
    // order, drawing from `rng`.
    void
    apply_noise(State &state, double dt, std::mt19937_64 &rng) const;

    // Outward unit normal of cell a for positions x and geometry g: the
    // direction of its centre on the sphere, of its vector area otherwise.
    Vec3
    cell_normal(const CellGeometry &g, unsigned int a) const
    {
      return act.sphere_constraint ? normalized(g.centre[a]) : normalized(g.vector_area[a]);
    }

    // Results of the last evaluate().
    double
    energy() const
    {
      return W;
    }
    const std::vector<Vec3> &
    traction() const
    {
      return f_active;
    }
    // -dW/dX (before the constraint).
    const std::vector<Vec3> &
    passive_force() const
    {
      return f_passive;
    }
    const CellGeometry &
    geometry() const
    {
      return geom;
    }
    // |xi sum X x v - sum X x f| / (|sum X x f| + xi R |v|_rms Nv): the torque
    // identity, which holds to round-off because passive and constraint forces
    // exert no torque.
    double
    torque_residual() const
    {
      return torque_error;
    }
    unsigned long
    n_evaluations() const
    {
      return evaluations;
    }
    // What a checkpoint keeps of the dynamics between steps: the cell velocities of the
    // last evaluation (the traction direction of the next one with TractionCoupling::velocity).
    const std::vector<Vec3> &
    cell_velocities() const
    {
      return cell_velocity;
    }
    // After set_network(): continue as from the checkpointed evaluation.
    void
    restore(unsigned long n_evaluations, const std::vector<Vec3> &cell_velocities);

  private:
    MechanicalParameters mech;
    ActiveParameters     act;
    Network              net;
    CellGeometry         geom;
    std::vector<Vec3>    gradient, f_active, f_passive, direction, cell_velocity;
    double               W            = 0;
    double               torque_error = 0;
    unsigned long        evaluations  = 0;
  };
} // namespace topofem::vertex_model
