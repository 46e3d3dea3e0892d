#pragma once
// Parameters of the active nematic (subsection "Active nematic").
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <topofem/active_fluid/parameters.h>
#include <topofem/active_nematic/q_tensor.h>
#include <topofem/core/checkpoint.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace topofem
{
  struct NematicPhysics
  {
    double eta = 1;    // shear viscosity
    double Gamma = 1;  // rotational mobility (1 / rotational viscosity of Q)
    double xi = 0;     // flow-alignment parameter xi_Q
    double zeta = 0;   // activity: sigma_a = -zeta Q, zeta > 0 extensile
    double L1 = 1, L2 = 0; // elasticity L1/2 |grad Q|^2 + L2/2 |div Q|^2
    bool   flow = true;    // false: v = 0 (relaxational dynamics), no Stokes problem
    nematic::LandauDeGennes bulk;
    // Viscoelastic gel: an upper-convected Maxwell stress of viscosity eta_p
    // and relaxation time tau (eta_p = 0: none, nothing is built).
    double polymer_viscosity = 0, relaxation_time = 1;
    // Its initial value (null: zero), components xx, yy, (zz,) xy, (xz, yz).
    std::string initial_polymer_stress; // expressions, parsed by the model

    bool
    viscoelastic() const
    {
      return polymer_viscosity > 0;
    }

    bool
    active() const
    {
      return zeta != 0;
    }
    std::map<std::string, double>
    constants(unsigned int dim) const;
  };

  // A point (2D) or line along z (3D) defect of the initial director angle:
  // theta += charge * atan2(y - y0, x - x0) + phase.
  struct NematicDefect
  {
    double x0 = 0, y0 = 0, charge = 0.5, phase = 0;
  };

  template <int dim>
  struct InitialOrder
  {
    std::shared_ptr<dealii::FunctionParser<dim>> angle;    // director angle in the xy plane
    std::shared_ptr<dealii::FunctionParser<dim>> director; // or a director field (overrides the angle)
    std::vector<NematicDefect>                   defects;
    double       order            = 0; // S of the initial Q
    double       core_radius      = 0; // > 0: S * prod r / sqrt(r^2 + r_c^2)
    double       random_amplitude = 0;
    unsigned int seed             = 1;
    // Periods of x and y (0: not periodic), set from the mesh when the run
    // starts: the defects' angle field is then that of their periodic images
    // (see defect_angle).
    std::array<double, 2> period{{0, 0}};

    // sum_j k_j arg(z - z_j) + phases, periodic along the periodic directions.
    double
    defect_angle(const dealii::Point<dim> &x) const;
    dealii::Tensor<2, dim>
    value(const dealii::Point<dim> &x) const;
  };

  template <int dim>
  struct OrderBoundaryConditions
  {
    std::map<unsigned int, Anchoring> strong, weak;
    double weak_strength = 1; // W in W/2 |Q - Q0|^2 on the boundary
    double order         = 0; // S of the anchored Q0
    std::shared_ptr<dealii::FunctionParser<dim>> angle, vector;
  };

  struct NematicTimeStepping
  {
    double       end_time = 1, initial_step = 1e-2, tolerance = 1e-4;
    double       minimum_step = 1e-10, maximum_step = 1;
    bool         fixed_step    = true;
    unsigned int maximum_steps = 1000000;
    double       bulk_stabilisation = -1;     // < 0: automatic
    double       backflow_stabilisation = -1; // < 0: automatic
  };

  extern const std::string active_nematic_fields;
  // What a restart from a checkpoint may change (for the messages).
  extern const std::string active_nematic_restart_may_change;

  void
  declare_active_nematic_parameters(dealii::ParameterHandler &prm);

  template <int dim>
  struct ActiveNematicParameters
  {
    void
    parse(dealii::ParameterHandler &prm);

    unsigned int                 order_degree = 2, velocity_degree = 2;
    NematicPhysics               physics;
    InitialOrder<dim>            initial;
    OrderBoundaryConditions<dim> order_bc;
    NematicTimeStepping          time;
    PolarityRefinement           refinement;
    double                       output_interval = 0;
    bool                         count_defects   = false;
    int                          stop_at_defects = -1; // >= 0: stop once the count is this (after step 0)
    CheckpointParameters         checkpoint;
    // The entries a restart must not change (set by the model's parse_parameters).
    ParameterFingerprint         fingerprint;
  };
} // namespace topofem
