#pragma once
// The Taylor–Hood Stokes core, reused by every fluid model:
//
//   -div(2 eta eps(u)) + grad p = f,   div u = 0,
//
// with Q(k+1)/Q(k) elements on a distributed mesh, boundary conditions per
// boundary id (no-slip, prescribed velocity, free slip, traction, periodic,
// and the natural zero traction on every other boundary), and two solvers:
// FGMRES with a block upper-triangular preconditioner (AMG on the velocity
// block, the viscosity-scaled pressure mass matrix for the Schur complement),
// or a sparse direct solver for small problems.
#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <topofem/mesh/mesh.h>

#include <functional>
#include <set>

namespace topofem
{
  // Velocity boundary conditions by boundary id (subsection "Boundary conditions").
  template <int dim>
  struct VelocityBoundaryConditions
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    // Reads the subsection; prm at the top level.
    void
    parse_parameters(dealii::ParameterHandler &prm);

    std::set<dealii::types::boundary_id> no_slip, prescribed, free_slip, traction;
    // Navier slip: v.n = 0 and tangential traction -slip_friction v_t.
    std::set<dealii::types::boundary_id> navier_slip;
    double                               slip_friction = 0;

    // Navier-slip walls with friction (their dissipation enters energy balances).
    bool
    has_wall_friction() const
    {
      return slip_friction > 0 && !navier_slip.empty();
    }

    // The boundaries with v.n = 0 (free slip and Navier slip).
    std::set<dealii::types::boundary_id>
    no_normal_flux() const
    {
      std::set<dealii::types::boundary_id> ids = free_slip;
      ids.insert(navier_slip.begin(), navier_slip.end());
      return ids;
    }
    // dim + 1 components (the last, pressure, is ignored); time is the variable t.
    std::shared_ptr<dealii::Function<dim>> prescribed_velocity;
    // Traction t(x, n) on traction boundaries: (sigma - p I) n = t.
    std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &, const dealii::Tensor<1, dim> &)>
      traction_function;
  };

  struct StokesSolverParameters
  {
    // velocity_block_default: the model's default of 'Velocity block'.
    static void
    declare_parameters(dealii::ParameterHandler &prm, const std::string &velocity_block_default = "V-cycle");
    // Reads subsection "Solver" of the current subsection.
    void
    parse_parameters(dealii::ParameterHandler &prm);

    bool         direct                  = false;
    double       relative_tolerance      = 1e-10;
    unsigned int maximum_iterations      = 1000;
    // Inverse of the velocity block inside the preconditioner; 'automatic'
    // resolves by dimension: CG in 3D, the V-cycle in 2D.
    enum class VelocityBlock
    {
      automatic,
      v_cycle,
      cg
    };
    VelocityBlock velocity_block = VelocityBlock::v_cycle;
    bool
    inner_cg(const unsigned int dim) const
    {
      return velocity_block == VelocityBlock::automatic ? dim == 3 : velocity_block == VelocityBlock::cg;
    }
    // For start-up logs: "FGMRES, velocity block AMG-CG to 1e-2" and the like.
    std::string
    description(unsigned int dim) const;
    // Build the velocity AMG from the velocity block without its couplings
    // between components (cheaper hierarchy, spectrally equivalent by Korn's
    // inequality) instead of the full symmetric-gradient block.
    bool         amg_on_component_blocks = true;
    std::string  amg_smoother            = "Chebyshev"; // ML smoother type
    unsigned int amg_smoother_sweeps     = 4;
    double       amg_aggregation_threshold = 1e-4;
    // Schur complement inverse: CG on the pressure mass matrix to 1e-3
    // (false) or one Jacobi sweep with its diagonal (true).
    bool         diagonal_schur          = false;
    bool         verbose                 = false;
  };

  // What the last solve did, for logs and statistics.
  struct StokesSolveReport
  {
    unsigned int outer_iterations = 0;
    unsigned int inner_velocity_iterations = 0;
    unsigned int inner_schur_iterations = 0;
    double       initial_residual = 0, final_residual = 0;
    double       preconditioner_setup_time = 0, iteration_time = 0; // wall seconds
  };

  template <int dim>
  class StokesSolver
  {
  public:
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;

    // Coefficients and data of one solve.
    // Coefficients and data of one solve. The optional anisotropic viscosity
    // adds the stress c (q : eps(u)) q to the operator, with c = gamma nu^2 and
    // q the polar order tensor of the active fluid (for div u = 0, q : eps(u) =
    // p.eps(u).p, and this form keeps the operator symmetric positive). The
    // optional extra stress sigma enters as div(sigma) on the right-hand side,
    // integrated by parts, so traction boundaries see the total stress.
    struct Data
    {
      std::function<double(const dealii::Point<dim> &)>                 viscosity;
      std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)> body_force;
      std::function<double(const dealii::Point<dim> &)>                 anisotropic_viscosity;
      std::function<dealii::SymmetricTensor<2, dim>(const dealii::Point<dim> &)> order_tensor;
      std::function<dealii::Tensor<2, dim>(const dealii::Point<dim> &)> extra_stress;

      // Coefficients at one quadrature point.
      struct PointCoefficients
      {
        double                          viscosity             = 0;
        double                          anisotropic_viscosity = 0;
        dealii::SymmetricTensor<2, dim> order_tensor;
        dealii::Tensor<1, dim>          body_force;
        dealii::Tensor<2, dim>          extra_stress;
      };
      // For coefficients that are finite element fields: fills the coefficients
      // at the points of quadrature() on one cell, and replaces the pointwise
      // functions above. The flags say which terms it supplies.
      std::function<void(const typename dealii::Triangulation<dim>::active_cell_iterator &,
                         std::vector<PointCoefficients> &)>
           cell_coefficients;
      bool cell_anisotropic_viscosity = false, cell_extra_stress = false;

      // Surface tension on free surfaces (traction-free otherwise): the traction
      // -sigma kappa n enters as -sigma oint div_Gamma phi (no curvature needed),
      // plus the semi-implicit part surface_tension_step sigma oint grad_Gamma u :
      // grad_Gamma phi, which lets the surface move with x + dt u inside the
      // tension term (Baensch 2001) and keeps large steps stable.
      std::set<dealii::types::boundary_id> surface_tension_boundaries;
      double                               surface_tension = 0, surface_tension_step = 0;
    };

    StokesSolver(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
                 const dealii::Mapping<dim>                              &mapping,
                 unsigned int                                             velocity_degree,
                 const VelocityBoundaryConditions<dim>                   &boundary_conditions,
                 const std::vector<PeriodicPair>                         &periodic_pairs,
                 const StokesSolverParameters                            &parameters);

    // Distributes DoFs (velocity block, pressure block) and builds the constraints
    // and matrices. Boundary data are evaluated at `time`.
    void
    setup_dofs(double time = 0);

    // Assembles matrix and right-hand side, or (matrix_too = false, when only
    // the forcing changed) the right-hand side alone, keeping the matrix and
    // its preconditioner.
    void
    assemble(const Data &data, bool matrix_too = true);

    // Re-evaluates the prescribed boundary velocities at `time` (the matrix and
    // its preconditioner stay; the next assembly lifts the new values).
    void
    set_boundary_time(const double time)
    {
      make_constraints(time);
    }

    // The cell quadrature of the assembly (for cell_coefficients).
    dealii::QGauss<dim>
    quadrature() const
    {
      return dealii::QGauss<dim>(fe.degree + 1);
    }

    // Solves with the current solution as the initial guess; throws
    // std::runtime_error naming initial, final and required residual on failure.
    StokesSolveReport
    solve();

    const dealii::DoFHandler<dim> &
    get_dof_handler() const
    {
      return dof_handler;
    }
    const dealii::FESystem<dim> &
    get_fe() const
    {
      return fe;
    }
    // Ghosted solution (velocity block 0, pressure block 1).
    const BlockVector &
    solution() const
    {
      return ghosted_solution;
    }
    // The power the Navier-slip walls dissipate in the current solution,
    // beta oint |(I - nn) v|^2 (the projection of the operator's wall term); 0 without them.
    double
    wall_friction_dissipation() const;
    // Replaces the solution (e.g. by one transferred from an earlier mesh).
    void
    set_solution(const BlockVector &owned);

    const std::vector<dealii::IndexSet> &
    owned_partitioning() const
    {
      return owned;
    }
    const std::vector<dealii::IndexSet> &
    relevant_partitioning() const
    {
      return relevant;
    }

    // True if only velocity boundary conditions are prescribed, so that the
    // pressure is determined up to a constant (normalised to mean zero).
    bool
    pressure_has_nullspace() const
    {
      return pressure_nullspace;
    }

    dealii::types::global_dof_index
    n_dofs() const
    {
      return dof_handler.n_dofs();
    }

  private:
    void
    make_constraints(double time);

    template <typename MatrixType, typename VectorType>
    void
    assemble_into(const Data &data, MatrixType &matrix, VectorType &rhs, bool matrix_too, bool with_preconditioner_matrix);

    StokesSolveReport
    solve_iteratively();
    StokesSolveReport
    solve_directly();

    void
    normalise_pressure(BlockVector &owned_solution) const;

    MPI_Comm                                                 communicator;
    const dealii::parallel::distributed::Triangulation<dim> &triangulation;
    const dealii::Mapping<dim>                              &mapping;
    const VelocityBoundaryConditions<dim>                   &boundary_conditions;
    const std::vector<PeriodicPair>                         &periodic_pairs;
    const StokesSolverParameters                             parameters;

    dealii::FESystem<dim>             fe;
    dealii::DoFHandler<dim>           dof_handler;
    dealii::AffineConstraints<double> constraints;
    std::vector<dealii::IndexSet>     owned, relevant;
    bool                              pressure_nullspace = false;
    // Directions d in which a uniform translation is a null mode (periodic or
    // free-slip walls parallel to e_d only); the net force along them is
    // removed from the right-hand side and the mean velocity from the solution.
    // One velocity DoF per direction is pinned (its row dropped): the removed
    // force is the uniform int f / |Omega| at every other DoF and the pinned
    // row follows from the rest, so that v_h solves the full system with the
    // uniform force removed and (f, v_h) is the power of the whole load.
    std::vector<unsigned int>                       translation_directions;
    std::vector<dealii::types::global_dof_index>    pinned_velocity_dofs;    // per direction
    std::vector<dealii::IndexSet>                   velocity_component_dofs; // owned, per component
    std::vector<dealii::TrilinosWrappers::MPI::Vector> translation_weights;  // int phi_i, per direction (pinned DoF included)
    double                                          domain_volume = 0;
    dealii::Tensor<1, dim>                          net_body_force; // int f of the last assembly
    void
    find_translation_modes();
    template <typename VectorType>
    void
    remove_net_force(VectorType &rhs) const;
    void
    remove_mean_velocity(BlockVector &solution) const;
    dealii::types::global_dof_index   pinned_pressure_dof = dealii::numbers::invalid_dof_index;

    dealii::TrilinosWrappers::BlockSparseMatrix system_matrix;
    dealii::TrilinosWrappers::BlockSparseMatrix preconditioner_matrix; // 1/eta pressure mass (+ velocity component blocks)
    dealii::TrilinosWrappers::SparseMatrix      monolithic_matrix;           // direct solver only
    dealii::TrilinosWrappers::MPI::Vector       monolithic_rhs;
    BlockVector                                 system_rhs, owned_solution, ghosted_solution;

    // Kept between solves with the same matrix.
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG>    velocity_amg;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionJacobi> mass_jacobi;
    std::unique_ptr<dealii::SolverControl>                        direct_control;
    std::unique_ptr<dealii::TrilinosWrappers::SolverDirect>       direct_factorisation;
  };
} // namespace topofem
