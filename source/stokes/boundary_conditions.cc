#include <deal.II/base/parameter_handler.h>

#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/stokes/stokes_solver.h>

#include <sstream>

namespace topofem
{
  using namespace dealii;

  template <int dim>
  void
  VelocityBoundaryConditions<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    prm.declare_entry("No-slip boundaries", "", Patterns::Anything(),
                      "Comma-separated boundary ids with v = 0.");
    prm.declare_entry("Prescribed velocity boundaries", "", Patterns::Anything(),
                      "Comma-separated boundary ids with v = 'Prescribed velocity' (or the "
                      "exact solution in a convergence study).");
    prm.declare_entry("Prescribed velocity", "0; 0; 0", Patterns::Anything(),
                      "Velocity on the prescribed boundaries: 'Dimension' expressions in x, y, "
                      "(z,) t separated by ';'.");
    prm.declare_entry("Free-slip boundaries", "", Patterns::Anything(),
                      "Comma-separated boundary ids with v.n = 0 and zero tangential traction.");
    prm.declare_entry("Navier-slip boundaries", "", Patterns::Anything(),
                      "Comma-separated boundary ids with v.n = 0 and the tangential traction "
                      "-'Slip friction coefficient' v_t (Navier's slip law; slip length eta / friction).");
    prm.declare_entry("Slip friction coefficient", "1", Patterns::Double(0),
                      "beta of the Navier-slip boundaries: (sigma n)_t = -beta v_t (0: free slip).");
    prm.declare_entry("Traction boundaries", "", Patterns::Anything(),
                      "Comma-separated boundary ids with (sigma - p I) n = 'Traction'. Every "
                      "boundary not listed anywhere (and not periodic) is traction-free.");
    prm.declare_entry("Traction", "0; 0; 0", Patterns::Anything(),
                      "Traction on the traction boundaries: 'Dimension' expressions in x, y, (z,) t.");
    prm.leave_subsection();
  }


  template <int dim>
  void
  VelocityBoundaryConditions<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    std::map<types::boundary_id, std::string> owner;
    auto read_ids = [&](const std::string &entry, std::set<types::boundary_id> &ids) {
      for (const unsigned int id : parse_boundary_ids("Boundary conditions/" + entry, prm.get(entry)))
        {
          if (owner.count(id))
            throw InputError("Boundary conditions/" + entry,
                             "boundary " + std::to_string(id) + " is also listed in '" + owner[id] +
                               "'; each boundary takes one condition");
          owner[id] = entry;
          ids.insert(id);
        }
    };
    read_ids("No-slip boundaries", no_slip);
    read_ids("Prescribed velocity boundaries", prescribed);
    read_ids("Free-slip boundaries", free_slip);
    read_ids("Traction boundaries", traction);
    read_ids("Navier-slip boundaries", navier_slip);
    slip_friction = prm.get_double("Slip friction coefficient");

    const std::string velocity = first_components(prm.get("Prescribed velocity"), dim);
    // Checked with dim components; evaluated with a zero pressure component appended.
    parse_expression<dim>("Boundary conditions/Prescribed velocity", velocity, dim);
    prescribed_velocity = parse_expression<dim>("Boundary conditions/Prescribed velocity",
                                                velocity + "; 0", dim + 1);
    std::shared_ptr<FunctionParser<dim>> traction_expression =
      parse_expression<dim>("Boundary conditions/Traction", first_components(prm.get("Traction"), dim), dim);
    traction_function = [traction_expression](const Point<dim> &x, const Tensor<1, dim> &) {
      Tensor<1, dim> t;
      for (unsigned int d = 0; d < dim; ++d)
        t[d] = traction_expression->value(x, d);
      return t;
    };
    prm.leave_subsection();
  }

  void
  StokesSolverParameters::declare_parameters(ParameterHandler &prm, const std::string &velocity_block_default)
  {
    prm.enter_subsection("Solver");
    prm.declare_entry("Type", "iterative", Patterns::Selection("iterative|direct"),
                      "'iterative': FGMRES with a block preconditioner (AMG on the velocity "
                      "block, viscosity-scaled pressure mass matrix for the Schur complement); "
                      "'direct': sparse LU, for small problems.");
    prm.declare_entry("Relative tolerance", "1e-10", Patterns::Double(0, 1),
                      "Outer residual reduction required of the iterative solver.");
    prm.declare_entry("Maximum iterations", "1000", Patterns::Integer(1),
                      "Outer iterations after which the solve fails with a report.");
    prm.declare_entry("Velocity block", velocity_block_default, Patterns::Selection("auto|V-cycle|CG"),
                      "Approximate inverse of the velocity block inside the preconditioner: one "
                      "AMG V-cycle (cheap) or AMG-preconditioned CG to 1e-2 (outer iterations "
                      "independent of the mesh: 9 on levels 3-5 of the 3D active fluid, where "
                      "the V-cycle's grow 24 -> 43); 'auto': CG in 3D, the V-cycle in 2D.");
    prm.declare_entry("AMG matrix", "component blocks", Patterns::Selection("component blocks|full velocity block"),
                      "Matrix the velocity AMG is built from: the velocity block without its "
                      "couplings between components (cheaper set-up and V-cycles; the usual "
                      "choice for no-slip and prescribed velocities) or the full "
                      "symmetric-gradient block (more robust with free-slip and traction "
                      "boundaries or strong anisotropic viscosity).");
    prm.declare_entry("AMG smoother", "Chebyshev",
                      Patterns::Selection("Chebyshev|symmetric Gauss-Seidel|Jacobi"),
                      "Smoother of the velocity AMG (ML). Chebyshev is the parallel default; "
                      "symmetric Gauss-Seidel is stronger per sweep and sequential within a process.");
    prm.declare_entry("AMG smoother sweeps", "4", Patterns::Integer(1, 10),
                      "Smoother sweeps (Chebyshev: polynomial degree) per level of the velocity AMG "
                      "(4: fewer outer iterations than 2 at equal or lower cost, measured on the 2D "
                      "and 3D step-56 problems and the 3D active fluid; doc/performance.md).");
    prm.declare_entry("AMG aggregation threshold", "1e-4", Patterns::Double(0, 1),
                      "ML drops couplings weaker than this (relative to the diagonal) when it "
                      "forms aggregates: larger values give more levels and dearer V-cycles.");
    prm.declare_entry("Schur complement", "CG on pressure mass",
                      Patterns::Selection("CG on pressure mass|diagonal of pressure mass"),
                      "Inverse of the Schur complement approximation M_p(1/eta) inside the "
                      "preconditioner: Jacobi-preconditioned CG to 1e-3, or one application of its "
                      "inverse diagonal (spectrally equivalent for Q(k) pressures, cheaper).");
    prm.declare_entry("Verbose", "false", Patterns::Bool(), "Log every solve's iterations.");
    prm.leave_subsection();
  }

  std::string
  StokesSolverParameters::description(const unsigned int dim) const
  {
    if (direct)
      return "direct solver (sparse LU)";
    std::ostringstream s;
    s << "FGMRES, velocity block " << (inner_cg(dim) ? "AMG-CG to 1e-2" : "one AMG V-cycle") << ", Schur complement "
      << (diagonal_schur ? "diagonal" : "CG") << " on the pressure mass, relative tolerance " << relative_tolerance;
    return s.str();
  }

  void
  StokesSolverParameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Solver");
    direct                  = prm.get("Type") == "direct";
    relative_tolerance      = prm.get_double("Relative tolerance");
    maximum_iterations      = prm.get_integer("Maximum iterations");
    const std::string block = prm.get("Velocity block");
    velocity_block          = block == "auto" ? VelocityBlock::automatic
                              : block == "CG" ? VelocityBlock::cg
                                              : VelocityBlock::v_cycle;
    amg_on_component_blocks = prm.get("AMG matrix") == "component blocks";
    amg_smoother            = prm.get("AMG smoother");
    amg_smoother_sweeps       = prm.get_integer("AMG smoother sweeps");
    amg_aggregation_threshold = prm.get_double("AMG aggregation threshold");
    diagonal_schur            = prm.get("Schur complement") == "diagonal of pressure mass";
    verbose                 = prm.get_bool("Verbose");
    prm.leave_subsection();
  }

  template struct VelocityBoundaryConditions<2>;
  template struct VelocityBoundaryConditions<3>;
} // namespace topofem
