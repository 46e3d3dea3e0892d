#pragma once
// The upper-convected Maxwell stress of a viscoelastic gel,
//   tau (d_t Sigma + (v.grad) Sigma - W Sigma - Sigma W^T) + Sigma = 2 eta_p D,  W = grad v,
// as a continuous Q(k) field of its dim (dim + 1)/2 components (xx, yy, (zz,)
// xy, (xz, yz)), advanced with the fluid model's SBDF2 weights: transport and
// stretching extrapolated, relaxation and the source 2 eta_p D(v^(n+1))/tau
// implicit, so that
//   Sigma^(n+1) = A + b 2 eta_p D(v^(n+1)),  b = (dt/tau)/(alpha + dt/tau),
//   A = [beta Sigma^n - c Sigma^(n-1) + dt (extrapolated transport, stretching)]/(alpha + dt/tau).
// The flow of the new state then solves the Stokes problem with the viscosity
// eta + b eta_p and the stress A: the coupling is implicit, second order, and
// as tau -> 0 (b -> 1, A -> 0) it is exactly the viscous fluid of viscosity
// eta + eta_p. At t = 0 (b = 0, A = Sigma(0)) the gel answers with its solvent.
#include <deal.II/base/function_parser.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/data_out.h>

#include <topofem/core/statistics.h>
#include <topofem/fem/serialized_vectors.h>
#include <topofem/mesh/mesh.h>

#include <memory>
#include <string>
#include <vector>

namespace topofem
{
  template <int dim>
  class MaxwellStress
  {
  public:
    using Vector      = dealii::TrilinosWrappers::MPI::Vector;
    using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;
    static constexpr unsigned int n_components = dim * (dim + 1) / 2;

    // `initial`: expressions of the components ("" for zero); entry names it in errors.
    MaxwellStress(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
                  const dealii::Mapping<dim> &mapping, unsigned int degree, unsigned int quadrature_degree,
                  const std::vector<PeriodicPair> &periodic_pairs, double viscosity, double relaxation_time,
                  const std::string &entry, const std::string &initial);

    void
    setup(MPI_Comm communicator);

    // b of the header (0 until the first step): the flow solve uses eta + b eta_p.
    double
    implicit_viscosity_factor() const
    {
      return b;
    }

    // A of the header (Sigma itself before the first step) at the points of
    // the cell quadrature of `cell`, for the flow solve.
    void
    explicit_stress(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
                    std::vector<dealii::Tensor<2, dim>>                             &values) const;

    // Sets up the step to the next state: A and b from the SBDF2 weights and
    // the explicit loads of the present and previous states (w = 0: load_n alone).
    void
    prepare_step(double alpha, double beta, double c, double w, double dt, const Vector &load_n, const Vector &load_1);

    // After the flow of the new state is solved: Sigma^(n+1) = A + b 2 eta_p D(v), projected.
    void
    complete_step(const dealii::DoFHandler<dim> &flow_dofs, const BlockVector &flow);

    // An adaptive step evaluates its new state before accepting it. After
    // complete_step: the largest nodal distance of Sigma^(n+1) from the
    // extrapolation sum_j weights[j] Sigma^(n-j) of the past states (at most
    // three), in units of the modulus G = eta_p/tau, i.e. of the conformation
    // C - I = Sigma/G, dimensionless like the fields whose error it joins.
    double
    extrapolation_distance(const std::vector<double> &weights) const;
    // A rejected step: back to Sigma^n and its history, as before prepare_step.
    void
    undo_step();

    struct Moments
    {
      double mean_xy = 0, mean_normal_difference = 0; // <Sigma_xy>, <Sigma_xx - Sigma_yy>
      double explicit_power = 0;                      // int A : grad v of the last flow solve
      // The stored elastic energy F_p = int G/2 (tr C - d - ln det C) of the conformation
      // C = I + Sigma/G (G = eta_p/tau), and its relaxation dissipation
      // G/(2 tau) int tr(C + C^-1 - 2 I): an upper-convected Maxwell gel obeys
      // dF_p/dt = int Sigma : D - that dissipation. Both need C positive definite
      // everywhere (`energy_defined`), which the model keeps if Sigma(0) has it.
      double elastic_energy = 0, relaxation_dissipation = 0;
      bool   energy_defined = true;
      // The gel's columns of a model's statistics: the mean stresses and, where defined, F_p
      // and its relaxation dissipation.
      void
      add_to(Statistics &statistics) const;
    };
    // The explicit load (-(v.grad) Sigma + W Sigma + Sigma W^T, phi) of the
    // present state and its flow, and the moments; `previous`: of Sigma^(n-1)
    // (a resumed run rebuilds the previous step's load).
    Moments
    assemble_load(const dealii::DoFHandler<dim> &flow_dofs, const BlockVector &flow, Vector &load,
                  bool previous = false) const;

    // Mesh adaptation between steps: Sigma^n, Sigma^(n-1), Sigma^(n-2) are attached to the
    // triangulation's next refinement, then interpolated onto the new mesh.
    void
    prepare_for_refinement();
    void
    interpolate_after_refinement();

    // Checkpoints. Between steps the state is Sigma^n, Sigma^(n-1) and Sigma^(n-2)
    // alone (A and b are set up again by prepare_step): all are attached to the
    // triangulation's next save(); the result must live until then.
    std::unique_ptr<SerializedVectors<dim, Vector>>
    prepare_checkpoint() const;
    // After the triangulation is loaded: sets up the space and reads them back.
    void
    load_checkpoint(MPI_Comm communicator);

    void
    add_to_output(dealii::DataOut<dim> &data_out);

    Vector
    new_load_vector() const
    {
      return Vector(owned, communicator);
    }

  private:
    // The space, its constraints and mass matrix on the present mesh; the states zero.
    void
    setup_space(MPI_Comm communicator);

    // M^-1 rhs (rhs is zeroed at constrained rows first).
    Vector
    solve_mass(Vector &rhs) const;

    const dealii::Mapping<dim>       &mapping;
    const std::vector<PeriodicPair>  &periodic_pairs;
    const unsigned int                quadrature_degree;
    const double                      eta_p, tau;
    dealii::FESystem<dim>             fe;
    dealii::DoFHandler<dim>           dof_handler;
    std::unique_ptr<dealii::FunctionParser<dim>> initial;
    MPI_Comm                          communicator;
    dealii::IndexSet                  owned, relevant;
    dealii::AffineConstraints<double> constraints, unused;
    dealii::TrilinosWrappers::SparseMatrix                mass;
    std::unique_ptr<dealii::TrilinosWrappers::PreconditionJacobi> mass_preconditioner;
    // Sigma^n, ..., Sigma^(n-3): state_3 only to undo a rejected step.
    Vector state, state_1, state_2, state_3, ghosted;
    Vector explicit_part; // A (ghosted)
    double b = 0;
    double explicit_power = 0; // int A : grad v of the last complete_step
    // Between prepare_for_refinement and interpolate_after_refinement.
    std::unique_ptr<dealii::parallel::distributed::SolutionTransfer<dim, Vector>> transfer;
    std::vector<Vector>                                                          refinement_states;
  };
} // namespace topofem
