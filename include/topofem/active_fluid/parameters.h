#pragma once
// Parameters of the active polar fluid (subsection "Active fluid"), read once
// and then fixed: which physics terms a scene enables follows from them.
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <topofem/active_fluid/frank_elasticity.h>
#include <topofem/active_fluid/polarity_file.h>
#include <topofem/core/checkpoint.h>
#include <topofem/fem/maxwell_parameters.h>
#include <topofem/mesh/moving_mesh.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace topofem
{
  // |p| below which a node counts as a melted defect core: renormalisation,
  // file input and the |p| statistics leave such nodes as they are.
  constexpr double melted_core_length = 0.5;

  // Material constants (physics.md §1 names).
  template <int dim>
  struct ActiveFluidPhysics
  {
    double eta = 1, gamma = 1, nu = 0, zeta = 0, lambda = 0;
    FrankElasticity<dim> frank;
    MaxwellParameters    polymer; // a viscoelastic active gel when enabled
    // dmu(x, t); null when the scene is passive (dmu = 0).
    std::shared_ptr<dealii::FunctionParser<dim>> dmu;
    // External force density; null when absent.
    std::shared_ptr<dealii::FunctionParser<dim>> external_force;
    // Source s(x, t) of the polarity equation, added as (I - p p) s (for
    // manufactured solutions); null when absent.
    std::shared_ptr<dealii::FunctionParser<dim>> polarity_source;

    double
    zeta_eff() const
    {
      return zeta + nu * gamma * lambda;
    }
    bool
    active() const
    {
      return dmu && zeta_eff() != 0;
    }
    // gamma nu^2, the coefficient of the implicit anisotropic viscosity.
    double
    anisotropic_viscosity() const
    {
      return gamma * nu * nu;
    }
    // Names usable as constants in every expression of the scene.
    std::map<std::string, double>
    constants() const;
  };

  // A point (2D) or line along z (3D) defect of the initial polarity angle:
  // theta += charge * atan2(y - y0, x - x0) + phase.
  struct PolarityDefect
  {
    std::string kind; // aster, vortex, spiral, antivortex
    double      x0 = 0, y0 = 0, charge = 1, phase = 0;
  };

  template <int dim>
  struct InitialPolarity
  {
    std::shared_ptr<dealii::FunctionParser<dim>> angle;  // in-plane angle theta(x)
    std::shared_ptr<dealii::FunctionParser<dim>> vector; // or a vector field (overrides the angle)
    std::vector<PolarityDefect>                  defects;
    double       random_amplitude = 0; // uniform angle noise in [-a, a]
    double       core_radius      = 0; // > 0: smooth defect cores, |p| = r / sqrt(r^2 + r_c^2)
    unsigned int seed             = 1;
    // Or read from a file (replaces all of the above); `from_file` is its
    // interpolant, bound to the mesh when the run starts.
    std::shared_ptr<PolarityFile<dim>>           file;
    std::shared_ptr<const dealii::Function<dim>> from_file;

    // The unit polarity at x (zero only if the expression is zero there). From
    // a file: normalised where |p| >= 1/2, kept where |p| < 1/2 (a melted
    // defect core, as the model's renormalisation keeps it).
    dealii::Tensor<1, dim>
    value(const dealii::Point<dim> &x) const;
  };

  // Polarity boundary conditions per boundary id.
  enum class Anchoring
  {
    initial,      // p keeps its initial value
    normal,       // p = n
    tangent,      // p = n rotated by +90 degrees (2D); in 3D the tangential part of the initial p
    angle,        // p = (cos a, sin a, 0) with a = "Anchoring angle"
    vector        // p = "Anchoring vector", normalised
  };

  // 'id: kind, id: kind' (kinds initial, normal, tangent, angle, vector); entry names the scene entry.
  std::map<unsigned int, Anchoring>
  parse_anchoring(const std::string &entry, const std::string &text);

  template <int dim>
  struct PolarityBoundaryConditions
  {
    std::map<unsigned int, Anchoring> strong, weak;
    double                            weak_strength = 1; // W in F_s = W/2 |p - p0|^2 on the boundary
    std::shared_ptr<dealii::FunctionParser<dim>> angle, vector;
  };

  enum class TimeIntegrator
  {
    explicit_abm2, // Adams-Bashforth-Moulton 2 predictor-corrector (PECE), explicit
    imex_bdf2,     // BDF2 with the elastic operator implicit, the rest extrapolated
    imex_bdf3      // the same at third order (BDF3, quadratic extrapolation)
  };

  struct TimeStepping
  {
    TimeIntegrator integrator       = TimeIntegrator::imex_bdf2;
    double         start_time       = 0;
    double         end_time         = 1;
    double         initial_step     = 1e-3;
    double         tolerance        = 1e-5;
    double         minimum_step     = 1e-12;
    double         maximum_step     = 1;
    bool           fixed_step       = false;
    unsigned int   maximum_steps    = 1000000;
    // Nodal length after a step: false, unit (melted cores left as they are);
    // true, the node's length before the step (smooth cores keep their profile).
    bool           keep_nodal_length = false;
    bool
    imex() const
    {
      return integrator != TimeIntegrator::explicit_abm2;
    }
    // The highest order of the integrator (reached once its history is long enough).
    unsigned int
    order() const
    {
      return integrator == TimeIntegrator::imex_bdf3 ? 3 : 2;
    }
    bool           pi_control                 = false; // else I control
    // IMEX: the flow coupling (the explicit remainder) at p^(n+1), solved by a
    // fixed-point iteration, instead of extrapolated.
    bool           implicit_coupling          = false;
    double         coupling_tolerance         = 0.01; // fraction of 'tolerance'
    unsigned int   maximum_coupling_iterations = 20;
  };

  struct PolarityRefinement
  {
    unsigned int every            = 0; // steps; 0: never
    double       refine_fraction  = 0.3;
    double       coarsen_fraction = 0.1;
    unsigned int minimum_level    = 0;
    unsigned int maximum_level    = 8;
    bool         at_defects       = false; // refine defect cells and their neighbours to the maximum level
  };

  // Subsection "Mesh refinement" of a fluid model whose order-parameter field
  // is named `field` (in the documentation); `defect_cells` completes "a cell
  // around which ..." for 'Refine at defects'.
  void
  declare_field_refinement(dealii::ParameterHandler &prm, const std::string &field, const std::string &defect_cells);
  // Reads it (prm inside the model's subsection); section prefixes entry names in errors.
  PolarityRefinement
  parse_field_refinement(dealii::ParameterHandler &prm, const std::string &section);

  template <int dim>
  struct ActiveFluidPostprocessors
  {
    bool                  mode = false; // Fourier mode of one polarity component
    dealii::Tensor<1, dim> mode_wave_vector;
    unsigned int          mode_component = 1;
    std::shared_ptr<dealii::FunctionParser<dim>> exact_velocity; // relative L2 and H1 velocity errors
    std::shared_ptr<dealii::FunctionParser<dim>> exact_polarity; // relative L2 and H1 polarity errors
    bool                  defects = false; // count winding-number defects (2D points, 3D line faces)
    bool                  rotation = false; // angular velocity of the flow about an axis
    dealii::Point<dim>    rotation_origin;
    dealii::Tensor<1, 3>  rotation_axis{{0, 0, 1}}; // unit; 2D: z
  };

  // The fields the model can write ("a|b|c").
  extern const std::string active_fluid_fields;

  // Declares every parameter of the model (also those of the shared parts).
  void
  declare_active_fluid_parameters(dealii::ParameterHandler &prm);

  template <int dim>
  struct ActiveFluidParameters
  {
    void
    parse(dealii::ParameterHandler &prm);

    unsigned int                     polarity_degree = 2, velocity_degree = 2;
    ActiveFluidPhysics<dim>          physics;
    InitialPolarity<dim>             initial;
    PolarityBoundaryConditions<dim>  polarity_bc;
    TimeStepping                     time;
    PolarityRefinement               refinement;
    ActiveFluidPostprocessors<dim>   postprocessors;
    CheckpointParameters             checkpoint;
    MovingMeshParameters             moving_mesh; // ALE; off unless it lists moving boundaries
    // The scene entries a restart must not change.
    ParameterFingerprint             fingerprint;
    double                           output_interval = 0;
    double                           backflow_stabilisation = -1; // < 0: automatic
    // The Ericksen stress as the body force -(grad p)^T h (its divergence up to
    // a gradient absorbed in the pressure): makes the semi-discrete energy
    // balance exact. With traction boundaries the stress form is used instead.
    bool ericksen_as_body_force = true;
  };
} // namespace topofem
