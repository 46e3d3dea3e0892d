#pragma once
// Implementation of the active polar fluid; instantiated in
// active_fluid_model_2d.cc and _3d.cc. See active_fluid_model.h for the
// discretisation.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/fem/dof_numbering.h>
#include <topofem/active_fluid/active_fluid_model.h>
#include <topofem/active_fluid/defects.h>
#include <topofem/active_fluid/parameters.h>
#include <topofem/fem/maxwell_stress.h>
#include <topofem/core/atomic_file.h>
#include <topofem/core/checkpoint.h>
#include <topofem/core/energy_balance.h>
#include <topofem/core/input_error.h>
#include <topofem/core/progress.h>
#include <topofem/core/run_context.h>
#include <topofem/fem/field_constraints.h>
#include <topofem/fem/field_output.h>
#include <topofem/fem/postprocessors.h>
#include <topofem/fem/refinement.h>
#include <topofem/mesh/moving_mesh.h>
#include <topofem/mesh/mesh.h>
#include <topofem/stokes/stokes_solver.h>

#include <array>
#include <cmath>
#include <complex>
#include <fstream>
#include <deque>
#include <optional>
#include <tuple>
#include <iomanip>
#include <set>
#include <sstream>

namespace topofem
{
  using namespace dealii;

  namespace internal
  {
    // Frank energy density of p (for output).
    template <int dim>
    class FrankEnergyDensity : public DataPostprocessorScalar<dim>
    {
    public:
      explicit FrankEnergyDensity(const FrankElasticity<dim> &frank)
        : DataPostprocessorScalar<dim>("frank_energy", update_values | update_gradients)
        , frank(frank)
      {}
      void
      evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &in,
                            std::vector<Vector<double>>                &out) const override
      {
        for (unsigned int q = 0; q < in.solution_values.size(); ++q)
          {
            Tensor<1, dim> p;
            Tensor<2, dim> g;
            for (unsigned int a = 0; a < dim; ++a)
              {
                p[a] = in.solution_values[q](a);
                g[a] = in.solution_gradients[q][a];
              }
            out[q](0) = frank.evaluate(p, g).energy_density;
          }
      }

    private:
      const FrankElasticity<dim> frank;
    };

    // I - p p / max(|p|^2, 1e-12): the projector onto the plane normal to p,
    // bounded near defect cores.
    template <int dim>
    inline Tensor<2, dim>
    normal_projector(const Tensor<1, dim> &p)
    {
      return unit_symmetric_tensor<dim>() - outer_product(p, p) / std::max(p * p, 1e-12);
    }

    // Weight of the relaxational terms: 1 where |p| >= 1/2, |p|^2 / (1/2)^2
    // inside a melted defect core, so that a core (p = 0) stays a core
    // instead of being driven by the singular h there.
    template <int dim>
    inline double
    core_weight(const Tensor<1, dim> &p)
    {
      return std::min(1.0, 4 * (p * p));
    }

    // Densities of the angular momentum (r x v).a and of the moment of inertia
    // |r|^2 about the axis a through the origin of `offset`, r the part of the
    // offset normal to a; in 2D a = e_z.
    template <int dim>
    inline std::pair<double, double>
    rotation_moments(const Tensor<1, dim> &offset, const Tensor<1, dim> &v, const Tensor<1, 3> &axis)
    {
      Tensor<1, 3> x, u;
      for (unsigned int c = 0; c < dim; ++c)
        {
          x[c] = offset[c];
          u[c] = v[c];
        }
      const Tensor<1, 3> r = x - (x * axis) * axis;
      return {cross_product_3d(r, u) * axis, r * r};
    }

    // Relative L2 and H1-seminorm errors of a vector field against an exact
    // expression (null: nothing is summed), accumulated over quadrature points.
    template <int dim>
    struct ErrorSums
    {
      FunctionParser<dim> *exact;
      double               sums[4] = {0, 0, 0, 0}; // |e|^2, |u|^2, |grad e|^2, |grad u|^2
      ErrorSums(FunctionParser<dim> *exact, const double t)
        : exact(exact)
      {
        if (exact)
          exact->set_time(t);
      }
      void
      add(const Point<dim> &x, const Tensor<1, dim> &value, const Tensor<2, dim> &gradient, const double JxW)
      {
        if (!exact)
          return;
        for (unsigned int c = 0; c < dim; ++c)
          {
            const double         u      = exact->value(x, c);
            const Tensor<1, dim> grad_u = exact->gradient(x, c);
            sums[0] += (value[c] - u) * (value[c] - u) * JxW;
            sums[1] += u * u * JxW;
            sums[2] += (gradient[c] - grad_u) * (gradient[c] - grad_u) * JxW;
            sums[3] += (grad_u * grad_u) * JxW;
          }
      }
      // (L2, H1) errors, relative where the exact field is not zero.
      std::pair<double, double>
      relative(const MPI_Comm communicator) const
      {
        double total[4];
        Utilities::MPI::sum(ArrayView<const double>(sums, 4), communicator, ArrayView<double>(total, 4));
        auto ratio = [](const double e, const double u) { return std::sqrt(u > 0 ? e / u : e); };
        return {ratio(total[0], total[1]), ratio(total[2], total[3])};
      }
    };

    template <int dim>
    inline SymmetricTensor<2, dim>
    order_tensor(const Tensor<1, dim> &p)
    {
      return symmetrize(outer_product(p, p)) - (p * p / dim) * unit_symmetric_tensor<dim>();
    }
  } // namespace internal

  template <int dim>
  class ActiveFluidModel : public Model
  {
  public:
    using Vector = TrilinosWrappers::MPI::Vector;

    void
    parse_parameters(ParameterHandler &prm) override;
    void
    run(RunContext &context) override;

  private:
    // Integrals over the domain at one state, for statistics and the energy balance.
    struct Diagnostics
    {
      double frank_energy = 0, kinetic_energy = 0, max_velocity = 0;
      double elastic_dissipation = 0, viscous_dissipation = 0, active_power = 0, external_power = 0;
      double source_power = 0; // -(h, (I - pp) s) of a polarity source
      double wall_friction_dissipation = 0; // beta int |v_t|^2 on Navier-slip walls
      double mode_amplitude = 0, velocity_error = 0, velocity_h1_error = 0;
      double angular_velocity = 0; // about Postprocessors/Rotation axis
      double polarity_error = 0, polarity_h1_error = 0;
      unsigned int stokes_iterations = 0;
      // -(h, R), R = M^-1 r the Galerkin rate: the partner of the physical
      // powers. It differs from energy_rate() by the power of the reactions
      // at strongly anchored nodes (where R is held at zero but the rate is
      // not) and by the Stokes solver's residual.
      double polarity_power = 0;
      // (h, R - R_T): the power of dropping the rate's part along p at the
      // nodes (project_to_tangent); dF_h/dt = polarity_power + projection_power.
      double projection_power = 0;
      // dF/dt predicted by the energy balance.
      double
      energy_rate() const
      {
        return -elastic_dissipation - viscous_dissipation - wall_friction_dissipation + active_power +
               external_power + source_power;
      }
    };

    // One evaluation of the right-hand side at a state p (after solving for h and v).
    struct Evaluation
    {
      Vector      rate;          // d_t p at the nodes (M^-1 r)
      Vector      explicit_part; // IMEX: r + B p / gamma, assembled
      Vector      assembled;     // r, assembled
      Diagnostics diagnostics;
      // Gels: the Maxwell stress's explicit load and moments at this state, and its flow
      // (checkpoints keep v^n and v^(n-1), from which a resume rebuilds both loads).
      Vector                               polymer_load;
      typename MaxwellStress<dim>::Moments polymer_moments;
      typename StokesSolver<dim>::BlockVector flow;
    };

    // Mesh-dependent set-up.
    void
    setup_polarity_space();
    void
    assemble_constant_matrices();
    std::vector<std::array<types::global_dof_index, dim>>
    owned_nodes() const;
    void
    apply_strong_anchoring(Vector &p) const;
    Tensor<1, dim>
    anchoring_direction(Anchoring kind, const Point<dim> &x, const Tensor<1, dim> &normal) const;
    // Rescales the independent nodes of p to unit length (melted cores left
    // as they are) or, with 'Nodal length = initial', to their length in
    // `before` (the state before the step; none: p keeps its lengths).
    void
    renormalise(Vector &p, const Vector *before) const;
    // Whether renormalise() rescales this node, of squared length norm2: not
    // anchored or hanging, not zero, and (unit lengths) not a melted core.
    bool
    holds_length(const std::array<types::global_dof_index, dim> &node, double norm2) const;
    // Drops the part of a nodal rate along p at the nodes holds_length()
    // selects, so that d_t p_h is tangent to the nodal spheres.
    void
    project_to_tangent(const Vector &p, Vector &rate) const;
    // max over the nodes of the part of p_new - p_reference normal to p_new:
    // the local error of a step, blind to the length that renormalisation restores.
    double
    step_difference(const Vector &p_new, const Vector &p_reference) const;

    // The pieces of one evaluation.
    void
    compute_molecular_field(const Vector &p, double &frank_energy);
    void
    solve_flow(double time, Diagnostics &diagnostics);
    void
    assemble_rate(double time, bool with_explicit_part, Evaluation &e);
    void
    // start_of_step: the state a step starts from; on a moving mesh the mesh
    // velocity of the coming step is taken from its flow.
    evaluate(const Vector &p, double time, bool with_explicit_part, Evaluation &e, bool start_of_step = false);
    // After the mesh moved: the geometry-dependent matrices and the flow's set-up.
    void
    follow_moving_mesh();
    void
    solve_mass(const Vector &rhs, Vector &x) const;

    // Time integrators: one attempted step of size dt from the state p^n
    // (with `current` its evaluation); returns the estimated local error
    // divided by the tolerance, sets p_new (not yet renormalised) and
    // attempt_order (the order of the step, for the step size control).
    double
    attempt_abm2(double dt, Vector &p_new);
    // IMEX BDF2 or BDF3 (as the history allows).
    double
    attempt_bdf(double dt, Vector &p_new);
    // The AMG hierarchy of M + factor B (formed afresh) for the implicit solves.
    void
    build_implicit_preconditioner(double factor);
    // The first fixed step of IMEX BDF3: 2 BDF1(dt/2, dt/2) - BDF1(dt), whose
    // local error O(dt^3) keeps the scheme third order (BDF1's O(dt^2) on
    // one step would cap it at second order).
    double
    attempt_extrapolated_start(double dt, Vector &p_new);
    // Extrapolation of the last accepted states to time + dt.
    void
    extrapolate(double dt, unsigned int order, Vector &p_predicted) const;
    // Milne's device for an SBDF step of `order` from history_length >= 1
    // accepted states: the weights of the extrapolation of p^n, p^(n-1), ...
    // to time + dt, and the factor that turns its distance from the new state
    // into the local error estimate.
    struct ExtrapolationEstimate
    {
      std::vector<double> weights;
      double              factor;
    };
    ExtrapolationEstimate
    extrapolation_estimate(double dt, unsigned int order) const;
    // The times of p^n, p^(n-1), p^(n-2), p^(n-3) relative to t^n.
    std::array<double, 4>
    history_times() const
    {
      return {0, -dt_1, -(dt_1 + dt_2), -(dt_1 + dt_2 + dt_3)};
    }

    void
    adapt_mesh();

    // The loop variables of run() that a checkpoint keeps (the integrator's
    // history and the mesh are members).
    struct RunState
    {
      unsigned int step = 0;
      double       dt = 0, next_output = 0, previous_energy = 0, previous_rate = 0;
      double       wall_time = 0;       // of the run up to the checkpoint
      bool         adapt_pending = false; // the last step skipped a due mesh adaptation
      double       last_error = 0;        // error/tolerance of the last accepted step (PI control)
      bool         previous_energy_defined = true; // gels: F_p existed at the last row
    };
    // Triangulation, every FE vector of the state and the integrator's
    // history, the scalars, the statistics table and the output index, into
    // <output>/checkpoint-<step>/, published atomically as <output>/checkpoint.
    void
    write_checkpoint(RunContext &context, const RunState &run_state);
    // Its files, into `directory` (checkpoint::write publishes them).
    void
    write_checkpoint_files(const std::filesystem::path &directory, RunContext &context, const RunState &run_state);
    // The reverse, onto the coarse mesh; sets up the spaces.
    void
    read_checkpoint(const std::filesystem::path &directory, RunContext &context, RunState &run_state);
    // The FE vectors of a checkpoint, in a fixed order (absent ones are zero).
    std::vector<Vector *>
    checkpointed_vectors();

    Defects<dim>
    find_defects_of(const Vector &p, bool trace_lines) const;
    void
    write_output(double time, RunContext &context);
    void
    report_startup(std::ostream &log) const;

    ActiveFluidParameters<dim>      prm;
    Mesh<dim>                       mesh;
    VelocityBoundaryConditions<dim> velocity_bc;
    StokesSolverParameters          stokes_parameters;
    FieldOutput<dim>                field_output;

    std::unique_ptr<parallel::distributed::Triangulation<dim>> triangulation;
    std::unique_ptr<Mapping<dim>>                              reference_mapping;
    const Mapping<dim>                                        *mapping = nullptr; // the current configuration
    std::unique_ptr<MovingMesh<dim>>                           moving_mesh;      // ALE scenes only
    // The step the semi-implicit surface tension looks ahead by (the step being taken).
    double surface_tension_step = 0;
    std::unique_ptr<StokesSolver<dim>>                         stokes;
    std::unique_ptr<FESystem<dim>>                             fe;
    std::unique_ptr<DoFHandler<dim>>                           dof_handler;
    MPI_Comm                                                   communicator;

    IndexSet                          owned_dofs, relevant_dofs;
    AffineConstraints<double>         increment_constraints; // hanging, periodic, zero on anchored boundaries
    AffineConstraints<double>         field_constraints;     // hanging, periodic (for h)
    TrilinosWrappers::SparseMatrix    mass, field_mass, elastic_operator, implicit_matrix;
    TrilinosWrappers::SparseMatrix    implicit_preconditioner_matrix; // the implicit matrix the AMG was built for
    std::unique_ptr<TrilinosWrappers::PreconditionJacobi> mass_preconditioner, field_mass_preconditioner;
    std::unique_ptr<TrilinosWrappers::PreconditionAMG>    implicit_preconditioner;
    double                            implicit_matrix_factor = -1; // M + factor B is in implicit_matrix
    double                            preconditioner_factor  = -1; // the factor its AMG was built for
    std::vector<std::array<types::global_dof_index, dim>> nodes;

    // p and h (ghosted) of the evaluation in progress.
    Vector polarity, molecular_field;
    // (h, phi_i) of the evaluation in progress (zero at constrained DoFs), so
    // that (h, q_h) = q . molecular_field_load for any FE function q.
    Vector molecular_field_load;
    // The accepted states p^n, p^(n-1), p^(n-2), p^(n-3) (owned; p^(n-3) for
    // BDF3's error estimate only) and their spacing.
    Vector       state, state_1, state_2, state_3;
    double       time = 0, dt_1 = 0, dt_2 = 0, dt_3 = 0;
    unsigned int history_length = 0; // accepted steps since the last (re)start
    Evaluation   current, previous;  // at p^n and p^(n-1)
    Evaluation   previous_2;         // BDF3: at p^(n-2)
    unsigned int attempt_order = 1;
    Evaluation   trial;              // ABM2: at the predictor; IMEX, implicit coupling: at the iterate
    unsigned int coupling_iterations = 0; // fixed-point iterations of the last attempted step
    std::string  attempt_note;            // why the last attempt failed, if not its error
    // The implicit operator is (1 + s) B / gamma: B/gamma relaxes the Frank
    // energy, and s = gamma (1 + |nu|)^2 / (4 eta) bounds the extra relaxation
    // by backflow (the flow coupling, extrapolated), so that the explicit
    // remainder is dominated by the implicit part and SBDF2 stays stable at
    // any dt (the scalar model y' = -a y_implicit + b y_extrapolated is stable
    // for 0 <= b < a).
    double       implicit_scale = 1;
    bool         stokes_matrix_current = false;
    bool         stokes_matrix_depends_on_p = false;
    std::unique_ptr<MaxwellStress<dim>> polymer;      // viscoelastic gels only
    double       assembled_polymer_viscosity = 0;     // b eta_p in the assembled Stokes matrix
    unsigned int total_rejected = 0;
    // The checkpoint this run continues from (Resume), if any.
    std::optional<std::filesystem::path> resume_from;
  };


  template <int dim>
  void
  ActiveFluidModel<dim>::parse_parameters(ParameterHandler &handler)
  {
    mesh.parse_parameters(handler);
    velocity_bc.parse_parameters(handler);
    prm.parse(handler);
    handler.enter_subsection("Active fluid");
    stokes_parameters.parse_parameters(handler);
    field_output.parse_parameters(handler, active_fluid_fields);
    handler.leave_subsection();
    if (!prm.physics.polymer.enabled() && field_output.enabled() && field_output.wants("polymer stress"))
      throw InputError("Active fluid/Output/Fields", "'polymer stress' needs 'Physics/Polymer viscosity' > 0");
    if (prm.polarity_degree > prm.velocity_degree)
      throw InputError("Active fluid/Polarity degree",
                       "may not exceed the velocity degree (" + std::to_string(prm.velocity_degree) +
                         "): both share one quadrature");
    if (!velocity_bc.traction.empty() || !prm.moving_mesh.free_surfaces.empty())
      prm.ericksen_as_body_force = false;
    if (prm.moving_mesh.enabled())
      {
        const std::string entry = "Active fluid/Moving mesh/Free surfaces";
        for (const auto id : prm.moving_mesh.free_surfaces)
          if (velocity_bc.no_slip.count(id) || velocity_bc.prescribed.count(id) ||
              velocity_bc.no_normal_flux().count(id) || velocity_bc.traction.count(id))
            throw InputError(entry, "boundary " + std::to_string(id) +
                                      " also has a velocity or traction condition under 'Boundary conditions'; a "
                                      "free surface is traction-free (total stress) apart from its surface tension");
        if (!mesh.periodic_pairs().empty())
          throw InputError("Active fluid/Moving mesh/Prescribed boundaries",
                           "moving meshes with periodic boundary pairs are not supported");
      }
    stokes_matrix_depends_on_p = prm.physics.anisotropic_viscosity() != 0;
    const double stabilisation = prm.backflow_stabilisation >= 0
                                   ? prm.backflow_stabilisation
                                   : prm.physics.gamma * std::pow(1 + std::abs(prm.physics.nu), 2) / (4 * prm.physics.eta);
    implicit_scale = (1 + stabilisation) / prm.physics.gamma;
    // SBDF3 with y' = -a y (implicit) + b y (extrapolated) is stable at every
    // dt for 0 <= b <= a/2 (SBDF2: b < a); b/a <= s/(1 + s) here.
    if (prm.time.integrator == TimeIntegrator::imex_bdf3 && !prm.time.implicit_coupling && stabilisation > 1)
      throw InputError("Active fluid/Time stepping/Integrator",
                       "'IMEX BDF3' with the extrapolated flow coupling is stable only for a backflow "
                       "stabilisation s <= 1, and s = " + std::to_string(stabilisation) +
                         (prm.backflow_stabilisation >= 0 ? " ('Backflow stabilisation')"
                                                          : " = gamma (1 + |nu|)^2 / (4 eta)") +
                         ": use 'IMEX BDF2', or 'Flow coupling = implicit'");

    // What a restart may change: the end, the step budget, output,
    // postprocessors and the checkpoint settings; nothing that alters the state.
    prm.fingerprint = parameter_fingerprint(handler, {"Model", "Dimension", "Mesh/", "Boundary conditions/", "Active fluid/"},
                                            {"Active fluid/Time stepping/End time", "Active fluid/Time stepping/Maximum steps",
                                             "Active fluid/Output/", "Active fluid/Postprocessors/",
                                             "Active fluid/Checkpoint/"});
    resume_from = checkpoint::resume_point(handler.get("Output directory"), prm.checkpoint.resume, prm.fingerprint,
                                           "Active fluid/Checkpoint/Resume",
                                           "the end time, 'Maximum steps', the output, the postprocessors and the "
                                           "checkpoint settings");
  }


  template <int dim>
  std::vector<std::array<types::global_dof_index, dim>>
  ActiveFluidModel<dim>::owned_nodes() const
  {
    // The dim DoFs of every locally owned support point.
    std::map<types::global_dof_index, std::array<types::global_dof_index, dim>> groups;
    std::vector<types::global_dof_index> dofs(fe->n_dofs_per_cell());
    const unsigned int n_base = fe->base_element(0).n_dofs_per_cell();
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int j = 0; j < n_base; ++j)
            {
              std::array<types::global_dof_index, dim> node;
              for (unsigned int c = 0; c < dim; ++c)
                node[c] = dofs[fe->component_to_system_index(c, j)];
              if (owned_dofs.is_element(node[0]))
                groups[node[0]] = node;
            }
        }
    std::vector<std::array<types::global_dof_index, dim>> result;
    for (const auto &[key, node] : groups)
      result.push_back(node);
    return result;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::setup_polarity_space()
  {
    distribute_dofs_in_mesh_order(*dof_handler, *fe);
    owned_dofs    = dof_handler->locally_owned_dofs();
    relevant_dofs = DoFTools::extract_locally_relevant_dofs(*dof_handler);

    std::set<types::boundary_id> anchored;
    for (const auto &[id, kind] : prm.polarity_bc.strong)
      anchored.insert(id);
    make_field_constraints(*dof_handler, mesh.periodic_pairs(), anchored, field_constraints, increment_constraints);

    polarity.reinit(owned_dofs, relevant_dofs, communicator);
    molecular_field.reinit(owned_dofs, relevant_dofs, communicator);
    molecular_field_load.reinit(owned_dofs, communicator);
    state.reinit(owned_dofs, communicator);
    state_1.reinit(owned_dofs, communicator);
    state_2.reinit(owned_dofs, communicator);
    state_3.reinit(owned_dofs, communicator);
    nodes = owned_nodes();
    assemble_constant_matrices();
    implicit_matrix_factor = -1;
    implicit_preconditioner.reset();
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::assemble_constant_matrices()
  {
    // Mass matrices (with and without the anchoring rows) and the implicit
    // elastic operator B (Frank, plus the weak anchoring's W |p|^2 term).
    auto make_matrix = [&](TrilinosWrappers::SparseMatrix &matrix, const AffineConstraints<double> &constraints) {
      reinit_field_matrix(matrix, *dof_handler, constraints, communicator);
    };
    make_matrix(mass, increment_constraints);
    make_matrix(field_mass, field_constraints);
    make_matrix(elastic_operator, increment_constraints);
    make_matrix(implicit_matrix, increment_constraints);

    const QGauss<dim>     quadrature = stokes->quadrature();
    const QGauss<dim - 1> face_quadrature(prm.velocity_degree + 1);
    FEValues<dim>         values(*mapping, *fe, quadrature, update_values | update_gradients | update_JxW_values);
    FEFaceValues<dim>     face_values(*mapping, *fe, face_quadrature, update_values | update_JxW_values);
    const unsigned int    n = fe->n_dofs_per_cell();
    FullMatrix<double>    cell_mass(n, n), cell_operator(n, n);
    std::vector<types::global_dof_index> dofs(n);
    const FEValuesExtractors::Vector     polarity_components(0);
    std::vector<Tensor<1, dim>>          phi(n);
    std::vector<Tensor<2, dim>>          grad_phi(n), flux_phi(n);
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          cell_mass     = 0;
          cell_operator = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              for (unsigned int k = 0; k < n; ++k)
                {
                  phi[k]      = values[polarity_components].value(k, q);
                  grad_phi[k] = values[polarity_components].gradient(k, q);
                  flux_phi[k] = prm.physics.frank.implicit_flux(grad_phi[k]);
                }
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  {
                    cell_mass(i, j) += phi[i] * phi[j] * values.JxW(q);
                    cell_operator(i, j) += scalar_product(flux_phi[j], grad_phi[i]) * values.JxW(q);
                  }
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) && prm.polarity_bc.weak.count(cell->face(f)->boundary_id()))
              {
                face_values.reinit(cell, f);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  for (unsigned int i = 0; i < n; ++i)
                    for (unsigned int j = 0; j < n; ++j)
                      cell_operator(i, j) += prm.polarity_bc.weak_strength *
                                             (face_values[polarity_components].value(i, q) *
                                              face_values[polarity_components].value(j, q)) *
                                             face_values.JxW(q);
              }
          cell->get_dof_indices(dofs);
          increment_constraints.distribute_local_to_global(cell_mass, dofs, mass);
          field_constraints.distribute_local_to_global(cell_mass, dofs, field_mass);
          increment_constraints.distribute_local_to_global(cell_operator, dofs, elastic_operator);
        }
    mass.compress(VectorOperation::add);
    field_mass.compress(VectorOperation::add);
    elastic_operator.compress(VectorOperation::add);
    mass_preconditioner       = std::make_unique<TrilinosWrappers::PreconditionJacobi>();
    field_mass_preconditioner = std::make_unique<TrilinosWrappers::PreconditionJacobi>();
    mass_preconditioner->initialize(mass);
    field_mass_preconditioner->initialize(field_mass);
  }


  template <int dim>
  Tensor<1, dim>
  ActiveFluidModel<dim>::anchoring_direction(const Anchoring kind, const Point<dim> &x,
                                             const Tensor<1, dim> &normal) const
  {
    Tensor<1, dim> p;
    switch (kind)
      {
        case Anchoring::initial:
          // As given, not normalised: a smooth defect core (|p| < 1) reaches
          // the wall continuously.
          return prm.initial.value(x);
        case Anchoring::normal:
          p = normal;
          break;
        case Anchoring::tangent:
          if constexpr (dim == 2)
            {
              p[0] = -normal[1];
              p[1] = normal[0];
            }
          else
            {
              const Tensor<1, dim> p0 = prm.initial.value(x);
              p                       = p0 - (p0 * normal) * normal;
              if (p.norm() < 1e-12)
                p = p0;
            }
          break;
        case Anchoring::angle:
          {
            const double a = prm.polarity_bc.angle->value(x);
            p[0]           = std::cos(a);
            p[1]           = std::sin(a);
            break;
          }
        case Anchoring::vector:
          for (unsigned int d = 0; d < dim; ++d)
            p[d] = prm.polarity_bc.vector->value(x, d);
          break;
      }
    const double norm = p.norm();
    return norm > 0 ? p / norm : p;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::apply_strong_anchoring(Vector &p) const
  {
    // Nodal values on anchored boundaries, from the averaged face normals at
    // each boundary node (corners get the mean direction). Ghost cells are
    // included so that every owned node sees all its faces.
    if (prm.polarity_bc.strong.empty())
      return;
    const Quadrature<dim - 1> nodes_on_face(fe->base_element(0).get_unit_face_support_points());
    FEFaceValues<dim> face_values(*mapping, fe->base_element(0), nodes_on_face,
                                  update_quadrature_points | update_normal_vectors);
    struct Node
    {
      Point<dim>     x;
      Tensor<1, dim> normal_sum;
      Anchoring      kind;
      std::array<types::global_dof_index, dim> dofs;
    };
    std::map<types::global_dof_index, Node> boundary_nodes;
    std::vector<types::global_dof_index>    face_dofs(fe->n_dofs_per_face());
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned() || cell->is_ghost())
        for (const unsigned int f : cell->face_indices())
          if (cell->at_boundary(f) && prm.polarity_bc.strong.count(cell->face(f)->boundary_id()))
            {
              face_values.reinit(cell, f);
              cell->face(f)->get_dof_indices(face_dofs);
              std::map<unsigned int, std::array<types::global_dof_index, dim>> by_node;
              for (unsigned int i = 0; i < face_dofs.size(); ++i)
                {
                  const auto base = fe->face_system_to_base_index(i);
                  by_node[base.second][base.first.second] = face_dofs[i];
                }
              for (const auto &[j, dofs] : by_node)
                {
                  Node &node = boundary_nodes[dofs[0]];
                  node.x     = face_values.quadrature_point(j);
                  node.normal_sum += face_values.normal_vector(j);
                  node.kind = prm.polarity_bc.strong.at(cell->face(f)->boundary_id());
                  node.dofs = dofs;
                }
            }
    for (const auto &[key, node] : boundary_nodes)
      if (owned_dofs.is_element(key))
        {
          const Tensor<1, dim> value =
            anchoring_direction(node.kind, node.x, node.normal_sum / std::max(node.normal_sum.norm(), 1e-300));
          for (unsigned int c = 0; c < dim; ++c)
            p[node.dofs[c]] = value[c];
        }
    p.compress(VectorOperation::insert);
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::renormalise(Vector &p, const Vector *before) const
  {
    const bool keep_length = prm.time.keep_nodal_length;
    if (keep_length && !before)
      return;
    for (const auto &node : nodes)
      {
        double norm2 = 0, target2 = 1;
        for (unsigned int c = 0; c < dim; ++c)
          norm2 += p[node[c]] * p[node[c]];
        if (!holds_length(node, norm2))
          continue;
        if (keep_length)
          {
            target2 = 0;
            for (unsigned int c = 0; c < dim; ++c)
              target2 += (*before)[node[c]] * (*before)[node[c]];
            if (target2 == 0)
              continue; // a zero stays a zero; a node that left zero keeps its length
          }
        const double scale = keep_length ? std::sqrt(target2 / norm2) : 1 / std::sqrt(norm2);
        for (unsigned int c = 0; c < dim; ++c)
          p[node[c]] *= scale;
      }
    p.compress(VectorOperation::insert);
    field_constraints.distribute(p);
  }


  template <int dim>
  bool
  ActiveFluidModel<dim>::holds_length(const std::array<types::global_dof_index, dim> &node, const double norm2) const
  {
    if (increment_constraints.is_constrained(node[0]))
      return false; // anchored or hanging
    if (norm2 == 0)
      return false;
    return prm.time.keep_nodal_length || norm2 >= melted_core_length * melted_core_length; // melted cores stay
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::project_to_tangent(const Vector &p, Vector &rate) const
  {
    // Renormalisation is a projection step; a projection method keeps the
    // order of its integrator only for a flow that stays on the manifold
    // (Hairer, Lubich, Wanner, Geometric Numerical Integration IV.4). The
    // nodal rate M^-1 r is not tangent at the nodes (by O(h^k)), and with it
    // every integrator fell to first order on large-amplitude fields.
    for (const auto &node : nodes)
      {
        Tensor<1, dim> direction, r;
        for (unsigned int c = 0; c < dim; ++c)
          {
            direction[c] = p[node[c]];
            r[c]         = rate[node[c]];
          }
        const double norm2 = direction.norm_square();
        if (!holds_length(node, norm2))
          continue;
        const double along = (r * direction) / norm2;
        for (unsigned int c = 0; c < dim; ++c)
          rate[node[c]] = r[c] - along * direction[c];
      }
    rate.compress(VectorOperation::insert);
  }


  template <int dim>
  double
  ActiveFluidModel<dim>::step_difference(const Vector &p_new, const Vector &p_reference) const
  {
    double largest = 0;
    for (const auto &node : nodes)
      {
        Tensor<1, dim> p, d;
        for (unsigned int c = 0; c < dim; ++c)
          {
            p[c] = p_new[node[c]];
            d[c] = p_new[node[c]] - p_reference[node[c]];
          }
        largest = std::max(largest, (internal::normal_projector(p) * d).norm());
      }
    return Utilities::MPI::max(largest, communicator);
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::solve_mass(const Vector &rhs, Vector &x) const
  {
    x.reinit(owned_dofs, communicator);
    SolverControl control(1000, 1e-13 * rhs.l2_norm() + 1e-300);
    SolverCG<Vector> cg(control);
    cg.solve(mass, x, rhs, *mass_preconditioner);
    increment_constraints.set_zero(x);
    increment_constraints.distribute(x);
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::compute_molecular_field(const Vector &p, double &frank_energy)
  {
    // (h, phi) = -int (df/dp . phi + P : grad phi) + oint_anchored (P n) . phi
    //            - W oint_weak (p - p0) . phi
    const QGauss<dim>     quadrature = stokes->quadrature();
    const QGauss<dim - 1> face_quadrature(prm.velocity_degree + 1);
    FEValues<dim>         values(*mapping, *fe, quadrature, update_values | update_gradients | update_JxW_values);
    FEFaceValues<dim>     face_values(*mapping, *fe, face_quadrature,
                                  update_values | update_gradients | update_normal_vectors |
                                    update_quadrature_points | update_JxW_values);
    const FEValuesExtractors::Vector components(0);
    const unsigned int               n = fe->n_dofs_per_cell();
    dealii::Vector<double>           cell_rhs(n);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<Tensor<1, dim>>      p_values(quadrature.size()), p_face(face_quadrature.size());
    std::vector<Tensor<2, dim>>      p_gradients(quadrature.size()), p_face_gradients(face_quadrature.size());
    Vector                           rhs(owned_dofs, communicator);
    double                           energy = 0;
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values[components].get_function_values(p, p_values);
          values[components].get_function_gradients(p, p_gradients);
          cell_rhs = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const auto d = prm.physics.frank.evaluate(p_values[q], p_gradients[q]);
              energy += d.energy_density * values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                cell_rhs(i) -= (d.d_p * values[components].value(i, q) +
                                scalar_product(d.d_grad_p, values[components].gradient(i, q))) *
                               values.JxW(q);
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f))
              {
                const types::boundary_id id     = cell->face(f)->boundary_id();
                const bool               strong = prm.polarity_bc.strong.count(id);
                const auto               weak   = prm.polarity_bc.weak.find(id);
                if (!strong && weak == prm.polarity_bc.weak.end())
                  continue;
                face_values.reinit(cell, f);
                face_values[components].get_function_values(p, p_face);
                face_values[components].get_function_gradients(p, p_face_gradients);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  {
                    Tensor<1, dim> boundary_force; // (P n) or -W (p - p0)
                    if (strong)
                      boundary_force = prm.physics.frank.evaluate(p_face[q], p_face_gradients[q]).d_grad_p *
                                       face_values.normal_vector(q);
                    else
                      {
                        const Tensor<1, dim> p0 = anchoring_direction(weak->second, face_values.quadrature_point(q),
                                                                      face_values.normal_vector(q));
                        const Tensor<1, dim> difference = p_face[q] - p0;
                        energy += 0.5 * prm.polarity_bc.weak_strength * (difference * difference) * face_values.JxW(q);
                        boundary_force = -prm.polarity_bc.weak_strength * difference;
                      }
                    for (unsigned int i = 0; i < n; ++i)
                      cell_rhs(i) += boundary_force * face_values[components].value(i, q) * face_values.JxW(q);
                  }
              }
          cell->get_dof_indices(dofs);
          field_constraints.distribute_local_to_global(cell_rhs, dofs, rhs);
        }
    rhs.compress(VectorOperation::add);
    frank_energy = Utilities::MPI::sum(energy, communicator);

    Vector        h(owned_dofs, communicator);
    SolverControl control(1000, 1e-13 * rhs.l2_norm() + 1e-300);
    SolverCG<Vector> cg(control);
    cg.solve(field_mass, h, rhs, *field_mass_preconditioner);
    field_constraints.distribute(h);
    molecular_field      = h;
    molecular_field_load = rhs;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::solve_flow(const double t, Diagnostics &diagnostics)
  {
    const auto &physics = prm.physics;
    if (physics.dmu)
      physics.dmu->set_time(t);
    if (physics.external_force)
      physics.external_force->set_time(t);
    const QGauss<dim> quadrature = stokes->quadrature();
    FEValues<dim>     values(*mapping, *fe, quadrature, update_values | update_gradients | update_quadrature_points);
    const FEValuesExtractors::Vector components(0);
    std::vector<Tensor<1, dim>> p_values(quadrature.size()), h_values(quadrature.size());
    std::vector<Tensor<2, dim>> p_gradients(quadrature.size());
    const bool   alignment   = physics.nu != 0;
    const bool   active      = physics.active();
    const double c_aniso     = physics.anisotropic_viscosity();
    const double zeta_eff    = physics.zeta_eff();

    // A gel's Maxwell stress: the implicit viscosity b eta_p of the step and its explicit part A.
    const double implicit_polymer_viscosity =
      polymer ? polymer->implicit_viscosity_factor() * physics.polymer.viscosity : 0.;
    if (implicit_polymer_viscosity != assembled_polymer_viscosity)
      stokes_matrix_current = false;
    assembled_polymer_viscosity = implicit_polymer_viscosity;
    std::vector<Tensor<2, dim>> polymer_stress(quadrature.size());

    typename StokesSolver<dim>::Data data;
    data.cell_anisotropic_viscosity = alignment;
    data.cell_extra_stress          = true;
    data.cell_coefficients = [&](const typename Triangulation<dim>::active_cell_iterator &tria_cell,
                                 std::vector<typename StokesSolver<dim>::Data::PointCoefficients> &coefficients) {
      const typename DoFHandler<dim>::active_cell_iterator cell(&dof_handler->get_triangulation(), tria_cell->level(),
                                                                tria_cell->index(), dof_handler.get());
      values.reinit(cell);
      if (polymer)
        polymer->explicit_stress(tria_cell, polymer_stress);
      values[components].get_function_values(polarity, p_values);
      values[components].get_function_gradients(polarity, p_gradients);
      values[components].get_function_values(molecular_field, h_values);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          auto                          &c = coefficients[q];
          const Tensor<1, dim>          &p = p_values[q];
          const Tensor<1, dim>          &h = h_values[q];
          const Tensor<1, dim>           h_perp = internal::normal_projector(p) * h;
          const SymmetricTensor<2, dim>  order  = internal::order_tensor(p);
          c.viscosity = physics.eta + implicit_polymer_viscosity;
          if (alignment)
            {
              c.anisotropic_viscosity = c_aniso;
              c.order_tensor          = order;
            }
          // Antisymmetric and flow-alignment stresses.
          // (weighted like the relaxation in the polarity equation, so that the
          // energy balance stays exact)
          const double         weight = internal::core_weight(p);
          const Tensor<2, dim> ph = weight * outer_product(p, h_perp), hp = weight * outer_product(h_perp, p);
          c.extra_stress = 0.5 * (ph - hp);
          if (alignment)
            c.extra_stress += 0.5 * physics.nu * (ph + hp);
          if (active)
            c.extra_stress -= zeta_eff * physics.dmu->value(values.quadrature_point(q)) * Tensor<2, dim>(order);
          if (polymer)
            c.extra_stress += polymer_stress[q];
          c.body_force = Tensor<1, dim>();
          if (physics.external_force)
            for (unsigned int d = 0; d < dim; ++d)
              c.body_force[d] = physics.external_force->value(values.quadrature_point(q), d);
          if (prm.ericksen_as_body_force)
            // -(grad p)^T h_perp: equal to -(grad p)^T h at |p| = 1, where
            // (grad p)^T p = grad |p|^2 / 2 = 0; without the h_par part that
            // is singular (~K/h^3) in a melted defect core and, being a
            // gradient, drives a spurious Taylor-Hood flow there. Its energy
            // partner is the projected advection in assemble_rate.
            c.body_force -= transpose(p_gradients[q]) * h_perp;
          else
            {
              const Tensor<2, dim> P = physics.frank.evaluate(p, p_gradients[q]).d_grad_p;
              // sigma_e[a][b] = -P[g][b] d_a p_g
              c.extra_stress -= transpose(p_gradients[q]) * P;
            }
        }
    };
    if (moving_mesh && prm.moving_mesh.surface_tension > 0)
      {
        data.surface_tension_boundaries = prm.moving_mesh.free_surfaces;
        data.surface_tension            = prm.moving_mesh.surface_tension;
        data.surface_tension_step       = surface_tension_step;
      }
    const bool matrix_too = !stokes_matrix_current || stokes_matrix_depends_on_p || moving_mesh;
    stokes->assemble(data, matrix_too);
    stokes_matrix_current = true;
    const StokesSolveReport report = stokes->solve();
    diagnostics.stokes_iterations  = report.outer_iterations;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::assemble_rate(const double t, const bool with_explicit_part, Evaluation &e)
  {
    // r_i = int R . phi_i with R = -(v.grad)p - w.p + (I - pp)(h/gamma - nu u.p),
    // and the diagnostics of the energy balance at this state.
    const auto       &physics = prm.physics;
    const QGauss<dim> quadrature = stokes->quadrature();
    const QGauss<dim - 1> face_quadrature(prm.velocity_degree + 1);
    FEValues<dim> values(*mapping, *fe, quadrature, update_values | update_gradients | update_quadrature_points |
                                                      update_JxW_values);
    FEValues<dim> flow_values(*mapping, stokes->get_fe(), quadrature, update_values | update_gradients);
    FEFaceValues<dim> face_values(*mapping, *fe, face_quadrature, update_values | update_JxW_values);
    // ALE: the polarity is transported relative to the mesh, with v - w.
    std::unique_ptr<FEValues<dim>> mesh_velocity_values;
    if (moving_mesh)
      mesh_velocity_values =
        std::make_unique<FEValues<dim>>(*mapping, moving_mesh->get_dof_handler().get_fe(), quadrature, update_values);
    const FEValuesExtractors::Vector components(0), velocity(0);
    const unsigned int               n = fe->n_dofs_per_cell();
    dealii::Vector<double>           cell_rate(n), cell_explicit(n);
    std::vector<types::global_dof_index> dofs(n);
    const unsigned int nq = quadrature.size();
    std::vector<Tensor<1, dim>> p_values(nq), h_values(nq), v_values(nq), w_values(nq), p_face(face_quadrature.size());
    std::vector<Tensor<2, dim>> p_gradients(nq), v_gradients(nq);
    e.assembled.reinit(owned_dofs, communicator);
    if (with_explicit_part)
      e.explicit_part.reinit(owned_dofs, communicator);
    Diagnostics &d = e.diagnostics;
    d.elastic_dissipation = d.viscous_dissipation = d.active_power = d.external_power = d.source_power = 0;
    d.kinetic_energy = d.max_velocity = 0;
    std::complex<double> mode = 0;
    double               volume = 0;
    double               angular_momentum = 0, moment_of_inertia = 0;
    // Squared errors and norms of the exact fields: velocity L2, H1; polarity L2, H1.
    internal::ErrorSums<dim> velocity_errors(prm.postprocessors.exact_velocity.get(), t),
      polarity_errors(prm.postprocessors.exact_polarity.get(), t);
    const double         zeta_eff = physics.zeta_eff();
    const auto          &flow     = stokes->solution();
    if (physics.polarity_source)
      physics.polarity_source->set_time(t);

    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          const typename DoFHandler<dim>::active_cell_iterator flow_cell(
            &dof_handler->get_triangulation(), cell->level(), cell->index(), &stokes->get_dof_handler());
          flow_values.reinit(flow_cell);
          values[components].get_function_values(polarity, p_values);
          values[components].get_function_gradients(polarity, p_gradients);
          values[components].get_function_values(molecular_field, h_values);
          flow_values[velocity].get_function_values(flow, v_values);
          flow_values[velocity].get_function_gradients(flow, v_gradients);
          if (moving_mesh)
            {
              mesh_velocity_values->reinit(typename DoFHandler<dim>::active_cell_iterator(
                &dof_handler->get_triangulation(), cell->level(), cell->index(), &moving_mesh->get_dof_handler()));
              (*mesh_velocity_values)[components].get_function_values(moving_mesh->velocity(), w_values);
            }
          cell_rate     = 0;
          cell_explicit = 0;
          for (unsigned int q = 0; q < nq; ++q)
            {
              const Tensor<1, dim> &p = p_values[q], &h = h_values[q], &v = v_values[q];
              const Tensor<2, dim> &grad_v = v_gradients[q];
              const Tensor<2, dim>  strain    = 0.5 * (grad_v + transpose(grad_v));
              const Tensor<2, dim>  vorticity = 0.5 * (transpose(grad_v) - grad_v); // w_ab = (d_a v_b - d_b v_a)/2
              const Tensor<2, dim>  projector = internal::normal_projector(p);
              const Tensor<1, dim>  h_perp    = projector * h;
              const double          weight    = internal::core_weight(p);
              // Advection projected normal to p: the partner of the Ericksen
              // force -(grad p)^T h_perp (exact discrete energy balance).
              const Tensor<1, dim>  relative  = moving_mesh ? v - w_values[q] : v;
              const Tensor<1, dim>  advection = prm.ericksen_as_body_force ? projector * (p_gradients[q] * relative)
                                                                          : p_gradients[q] * relative;
              // Co-rotation weighted like the antisymmetric stress it pairs with
              // ((h, w.p) = (h_perp, w.p) is its power), as are the relaxation and
              // flow alignment: inside a melted core all three are damped alike.
              Tensor<1, dim>        rate      = -advection - weight * (vorticity * p) + weight * h_perp / physics.gamma;
              if (physics.nu != 0)
                rate -= weight * physics.nu * (projector * (strain * p));
              const double JxW = values.JxW(q);
              const Point<dim> &x = values.quadrature_point(q);
              if (physics.polarity_source)
                {
                  Tensor<1, dim> source;
                  for (unsigned int c = 0; c < dim; ++c)
                    source[c] = physics.polarity_source->value(x, c);
                  rate += projector * source;
                  d.source_power -= (h_perp * source) * JxW;
                }
              for (unsigned int i = 0; i < n; ++i)
                cell_rate(i) += rate * values[components].value(i, q) * JxW;
              if (with_explicit_part)
                {
                  const Tensor<2, dim> flux = physics.frank.implicit_flux(p_gradients[q]) * implicit_scale;
                  for (unsigned int i = 0; i < n; ++i)
                    cell_explicit(i) += scalar_product(flux, values[components].gradient(i, q)) * JxW;
                }

              // Energy balance terms (physics.md §1), with q : u as in the operator.
              const SymmetricTensor<2, dim> order = internal::order_tensor(p);
              const double q_strain = order * symmetrize(strain);
              d.elastic_dissipation += weight * (h_perp * h_perp) / physics.gamma * JxW;
              d.viscous_dissipation +=
                (2 * physics.eta * scalar_product(strain, strain) + physics.anisotropic_viscosity() * q_strain * q_strain) * JxW;
              if (physics.active())
                d.active_power += zeta_eff * physics.dmu->value(x) * q_strain * JxW;
              if (physics.external_force)
                for (unsigned int c = 0; c < dim; ++c)
                  d.external_power += physics.external_force->value(x, c) * v[c] * JxW;
              d.kinetic_energy += 0.5 * (v * v) * JxW;
              d.max_velocity = std::max(d.max_velocity, v.norm());
              volume += JxW;
              if (prm.postprocessors.mode)
                mode += p[prm.postprocessors.mode_component] *
                        std::exp(std::complex<double>(0, -(prm.postprocessors.mode_wave_vector * x))) * JxW;
              velocity_errors.add(x, v, grad_v, JxW);
              polarity_errors.add(x, p, p_gradients[q], JxW);
              if (prm.postprocessors.rotation)
                {
                  const auto &[momentum, inertia] = internal::rotation_moments(
                    x - prm.postprocessors.rotation_origin, v, prm.postprocessors.rotation_axis);
                  angular_momentum += momentum * JxW;
                  moment_of_inertia += inertia * JxW;
                }
            }
          if (with_explicit_part && !prm.polarity_bc.weak.empty())
            for (const unsigned int f : cell->face_indices())
              if (cell->at_boundary(f) && prm.polarity_bc.weak.count(cell->face(f)->boundary_id()))
                {
                  face_values.reinit(cell, f);
                  face_values[components].get_function_values(polarity, p_face);
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    for (unsigned int i = 0; i < n; ++i)
                      cell_explicit(i) += prm.polarity_bc.weak_strength * implicit_scale *
                                          (p_face[q] * face_values[components].value(i, q)) * face_values.JxW(q);
                }
          cell->get_dof_indices(dofs);
          increment_constraints.distribute_local_to_global(cell_rate, dofs, e.assembled);
          if (with_explicit_part)
            {
              cell_explicit += cell_rate;
              increment_constraints.distribute_local_to_global(cell_explicit, dofs, e.explicit_part);
            }
        }
    e.assembled.compress(VectorOperation::add);
    if (with_explicit_part)
      e.explicit_part.compress(VectorOperation::add);
    double sums[] = {d.elastic_dissipation, d.viscous_dissipation, d.active_power, d.external_power,
                     d.kinetic_energy,      volume,                mode.real(),    mode.imag(),
                     d.source_power,        angular_momentum,      moment_of_inertia};
    Utilities::MPI::sum(ArrayView<const double>(sums, 11), communicator, ArrayView<double>(sums, 11));
    d.elastic_dissipation = sums[0];
    d.viscous_dissipation = sums[1];
    d.active_power        = sums[2];
    d.external_power      = sums[3];
    d.kinetic_energy      = sums[4];
    d.source_power        = sums[8];
    d.wall_friction_dissipation = stokes->wall_friction_dissipation();
    d.angular_velocity    = sums[10] > 0 ? sums[9] / sums[10] : 0;
    d.max_velocity        = Utilities::MPI::max(d.max_velocity, communicator);
    d.mode_amplitude      = 2 * std::abs(std::complex<double>(sums[6], sums[7])) / sums[5];
    std::tie(d.velocity_error, d.velocity_h1_error) = velocity_errors.relative(communicator);
    std::tie(d.polarity_error, d.polarity_h1_error) = polarity_errors.relative(communicator);
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::evaluate(const Vector &p, const double t, const bool with_explicit_part, Evaluation &e,
                                  const bool start_of_step)
  {
    polarity = p;
    compute_molecular_field(polarity, e.diagnostics.frank_energy);
    solve_flow(t, e.diagnostics);
    // A gel's stress follows the flow of each accepted state (only those start a step).
    if (polymer && start_of_step)
      {
        polymer->complete_step(stokes->get_dof_handler(), stokes->solution());
        e.polymer_moments = polymer->assemble_load(stokes->get_dof_handler(), stokes->solution(), e.polymer_load);
        e.flow            = stokes->solution();
      }
    if (moving_mesh && start_of_step)
      moving_mesh->compute_velocity(t, stokes->get_dof_handler(), stokes->solution(), true);
    assemble_rate(t, with_explicit_part, e);
    solve_mass(e.assembled, e.rate);
    e.diagnostics.polarity_power = -(molecular_field_load * e.rate);
    // The tangent rate, and the loads that carry it: r and N = r + B p/gamma
    // change by M (rate_T - rate), zero on the constrained rows.
    Vector dropped(e.rate);
    project_to_tangent(p, e.rate);
    dropped -= e.rate;
    increment_constraints.distribute(e.rate);
    e.diagnostics.projection_power = molecular_field_load * dropped;
    Vector dropped_load(owned_dofs, communicator);
    mass.vmult(dropped_load, dropped);
    increment_constraints.set_zero(dropped_load);
    e.assembled -= dropped_load;
    if (with_explicit_part)
      e.explicit_part -= dropped_load;
  }


  namespace internal
  {
    inline bool
    finite(const TrilinosWrappers::MPI::Vector &v)
    {
      return std::isfinite(v.l2_norm());
    }
  } // namespace internal



  template <int dim>
  void
  ActiveFluidModel<dim>::follow_moving_mesh()
  {
    const typename StokesSolver<dim>::BlockVector flow = stokes->solution();
    stokes->setup_dofs(time);
    stokes->set_solution(flow); // the initial guess on the moved mesh
    stokes_matrix_current = false;
    assemble_constant_matrices();
    implicit_matrix_factor = -1;
    implicit_preconditioner.reset();
  }


  namespace internal
  {
    // Weights of the Lagrange polynomial through `nodes` at x: its value
    // (derivative = false) or its derivative there.
    inline std::vector<double>
    lagrange_weights(const std::vector<double> &nodes, const double x, const bool derivative = false)
    {
      const std::size_t   n = nodes.size();
      std::vector<double> w(n, 0.);
      for (std::size_t j = 0; j < n; ++j)
        {
          double denominator = 1;
          for (std::size_t k = 0; k < n; ++k)
            if (k != j)
              denominator *= nodes[j] - nodes[k];
          if (!derivative)
            {
              double numerator = 1;
              for (std::size_t k = 0; k < n; ++k)
                if (k != j)
                  numerator *= x - nodes[k];
              w[j] = numerator / denominator;
            }
          else
            for (std::size_t m = 0; m < n; ++m) // d/dx prod_{k != j} (x - x_k)
              {
                if (m == j)
                  continue;
                double numerator = 1;
                for (std::size_t k = 0; k < n; ++k)
                  if (k != j && k != m)
                    numerator *= x - nodes[k];
                w[j] += numerator / denominator;
              }
        }
      return w;
    }
  } // namespace internal


  template <int dim>
  void
  ActiveFluidModel<dim>::extrapolate(const double dt, const unsigned int order, Vector &p) const
  {
    // Lagrange extrapolation through the last order + 1 states, to time + dt.
    const auto                nodes    = history_times();
    const Vector             *states[] = {&state, &state_1, &state_2, &state_3};
    const std::vector<double> w = internal::lagrange_weights({nodes.begin(), nodes.begin() + order + 1}, dt);
    p = state;
    p *= w[0];
    for (unsigned int j = 1; j <= order; ++j)
      p.add(w[j], *states[j]);
  }


  template <int dim>
  double
  ActiveFluidModel<dim>::attempt_abm2(const double dt, Vector &p_new)
  {
    // PECE: AB2 predictor (Euler on the first step), evaluation, AM2
    // (trapezoidal) corrector. Milne's device estimates the corrector's local
    // error: (1/6)|p_C - p_P| for AB2/AM2, (1/2)|p_C - p_P| for Euler/trapezoid.
    const bool first = history_length == 0;
    attempt_order    = first ? 1 : 2;
    Vector     predicted(state);
    if (first)
      predicted.add(dt, current.rate);
    else
      {
        const double w = dt / dt_1;
        predicted.add(dt * (1 + w / 2), current.rate, -dt * w / 2, previous.rate);
      }
    if (!internal::finite(predicted))
      return std::numeric_limits<double>::infinity();
    evaluate(predicted, time + dt, false, trial);
    p_new = state;
    p_new.add(dt / 2, current.rate, dt / 2, trial.rate);
    if (!internal::finite(p_new))
      return std::numeric_limits<double>::infinity();
    return (first ? 0.5 : 1.0 / 6.0) * step_difference(p_new, predicted) / prm.time.tolerance;
  }


  template <int dim>
  double
  ActiveFluidModel<dim>::attempt_extrapolated_start(const double dt, Vector &p_new)
  {
    Vector full(owned_dofs, communicator), half(owned_dofs, communicator);
    if (!std::isfinite(attempt_bdf(dt, full)) || !std::isfinite(attempt_bdf(dt / 2, half)))
      return std::numeric_limits<double>::infinity();
    // The second half step from the renormalised midpoint, as the step loop would take it.
    const Vector     start(state);
    const Evaluation start_evaluation(current);
    renormalise(half, &state);
    state = half;
    time += dt / 2;
    evaluate(state, time, true, current);
    const double error = attempt_bdf(dt / 2, p_new);
    time -= dt / 2;
    state   = start;
    current = start_evaluation;
    p_new *= 2;
    p_new -= full;
    return error;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::build_implicit_preconditioner(const double factor)
  {
    implicit_preconditioner_matrix.copy_from(mass);
    implicit_preconditioner_matrix.add(factor, elastic_operator);
    implicit_preconditioner = std::make_unique<TrilinosWrappers::PreconditionAMG>();
    TrilinosWrappers::PreconditionAMG::AdditionalData amg;
    amg.elliptic              = true;
    amg.higher_order_elements = prm.polarity_degree > 1;
    amg.n_cycles              = 1;
    implicit_preconditioner->initialize(implicit_preconditioner_matrix, amg);
    preconditioner_factor = factor;
  }


  template <int dim>
  double
  ActiveFluidModel<dim>::attempt_bdf(const double dt, Vector &p_new)
  {
    // Variable-step SBDFq for the increment delta = p^(n+1) - p^n, with
    // sum_j c_j p^(n+1-j) = dt p'(t^(n+1)) exact for polynomials of degree q:
    //   (a0 M + dt B/gamma) delta = sum_(j>=2) c_j M (p^n - p^(n+1-j))
    //                               + dt [sum_(j>=1) b_j N^(n+1-j) - N^n + r^n],
    // a0 = c_0, N = r + B p/gamma the explicit remainder extrapolated by the
    // weights b_j, r the full rate; SBDF1 on the first step, SBDF3 once three
    // steps give its error estimate a fourth state. B/gamma stands for
    // (1 + s) B/gamma (see implicit_scale).
    // The error estimate compares with the extrapolation of past states (which
    // carry no stiff transients, unlike an explicit predictor).
    const unsigned int order = history_length == 0                           ? 1
                               : prm.time.order() == 3 && history_length >= 3 ? 3
                                                                              : 2;
    attempt_order            = order;
    const auto                past  = history_times();
    std::vector<double>       times = {dt};
    times.insert(times.end(), past.begin(), past.begin() + order);
    std::vector<double>       c = internal::lagrange_weights(times, dt, true);
    const std::vector<double> b = internal::lagrange_weights({times.begin() + 1, times.end()}, dt);
    for (double &x : c)
      x *= dt;
    const double  a0            = c[0];
    const Vector *history[]     = {nullptr, &state, &state_1, &state_2};
    const Vector *remainders[]  = {nullptr, &current.explicit_part, &previous.explicit_part, &previous_2.explicit_part};
    // sum_(j>=2) (c_j / a0) M (p^n - p^(n+1-j)): the part of the step the history carries.
    Vector carried(owned_dofs, communicator);
    if (order >= 2)
      {
        Vector differences(owned_dofs, communicator);
        for (unsigned int j = 2; j <= order; ++j)
          differences.add(c[j] / a0, state, -c[j] / a0, *history[j]);
        mass.vmult(carried, differences);
      }
    const double factor = dt * implicit_scale / a0;
    // The matrix M + factor B follows every change of dt, formed afresh (an
    // update in place would carry the rounding of every earlier factor, which a
    // resumed run could not repeat). Its AMG hierarchy, built on a copy (its
    // Chebyshev smoother holds eigenvalue bounds of the matrix it was built
    // for), is rebuilt only when factor has moved by more than 2x: an adaptive
    // dt changes every step, and a slightly stale preconditioner costs an
    // iteration or so, far less than a new setup. Checkpoints keep the factor
    // it was built for, so a resumed run iterates with the same one.
    if (factor != implicit_matrix_factor)
      {
        implicit_matrix.copy_from(mass);
        implicit_matrix.add(factor, elastic_operator);
        implicit_matrix_factor = factor;
      }
    if (!implicit_preconditioner || factor > 2 * preconditioner_factor || factor < 0.5 * preconditioner_factor)
      build_implicit_preconditioner(factor);
    Vector rhs(carried);
    rhs.add(dt / a0, current.assembled);
    rhs.add(dt * (b[0] - 1) / a0, *remainders[1]);
    for (unsigned int j = 2; j <= order; ++j)
      rhs.add(dt * b[j - 1] / a0, *remainders[j]);
    // p_new = p^n + delta with (a0 M + dt (1 + s) B/gamma) delta = rhs.
    auto solve_increment = [&](Vector &rhs) {
      increment_constraints.set_zero(rhs);
      Vector        delta(owned_dofs, communicator);
      SolverControl control(1000, 1e-12 * rhs.l2_norm() + 1e-300);
      SolverCG<Vector> cg(control);
      try
        {
          cg.solve(implicit_matrix, delta, rhs, *implicit_preconditioner);
        }
      catch (const SolverControl::NoConvergence &)
        {
          return false;
        }
      increment_constraints.distribute(delta);
      p_new = state;
      p_new += delta;
      return internal::finite(p_new);
    };
    coupling_iterations = 0;
    attempt_note.clear();
    if (!solve_increment(rhs))
      return std::numeric_limits<double>::infinity();
    if (prm.time.implicit_coupling)
      {
        // The fully implicit step: the extrapolated remainder sum_j b_j N^(n+1-j)
        // replaced by N(p^(n+1)), by fixed-point iteration from the SBDF step.
        // The stabilisation s makes the map a contraction for the backflow
        // (its relaxation is at most s B/gamma, against (1 + s) B/gamma implicit).
        Vector fixed(carried), implicit_part(current.explicit_part);
        implicit_part -= current.assembled; // (1 + s) B p^n / gamma
        fixed.add(-dt / a0, implicit_part);
        // Anderson acceleration (depth 5) of the map G(x) = p^n + delta(N(x)):
        // with f = G(x) - x, the next iterate is G(x_k) - dG gamma, gamma the
        // least-squares fit of f_k by the differences dF of the last residuals.
        const double        stop = prm.time.coupling_tolerance * prm.time.tolerance;
        double              change = std::numeric_limits<double>::infinity();
        Vector              iterate(p_new);
        const unsigned int  depth = 5;
        std::deque<Vector>  residual_differences, image_differences;
        std::optional<Vector> last_residual, last_image;
        while (!(change <= stop))
          {
            if (coupling_iterations == prm.time.maximum_coupling_iterations)
              {
                std::ostringstream note;
                note << "the flow coupling did not converge in " << coupling_iterations
                     << " iterations (last correction " << change << ", needed " << stop << ")";
                attempt_note = note.str();
                return std::numeric_limits<double>::infinity();
              }
            ++coupling_iterations;
            evaluate(iterate, time + dt, true, trial);
            rhs = fixed;
            rhs.add(dt / a0, trial.explicit_part);
            if (!solve_increment(rhs))
              return std::numeric_limits<double>::infinity();
            change = step_difference(p_new, iterate);
            // p_new = G(iterate); residual f = G - x.
            Vector residual(p_new);
            residual -= iterate;
            if (last_residual)
              {
                residual_differences.emplace_back(residual);
                residual_differences.back() -= *last_residual;
                image_differences.emplace_back(p_new);
                image_differences.back() -= *last_image;
                if (residual_differences.size() > depth)
                  {
                    residual_differences.pop_front();
                    image_differences.pop_front();
                  }
              }
            last_residual = residual;
            last_image    = p_new;
            iterate       = p_new;
            const unsigned int m = residual_differences.size();
            if (m > 0 && !(change <= stop))
              {
                // Normal equations (dF^T dF + tiny I) gamma = dF^T f.
                FullMatrix<double>     gram(m, m);
                dealii::Vector<double> right(m), gamma(m);
                for (unsigned int i = 0; i < m; ++i)
                  {
                    right(i) = residual_differences[i] * residual;
                    for (unsigned int j = 0; j <= i; ++j)
                      gram(i, j) = gram(j, i) = residual_differences[i] * residual_differences[j];
                  }
                double trace = 0;
                for (unsigned int i = 0; i < m; ++i)
                  trace += gram(i, i);
                for (unsigned int i = 0; i < m; ++i)
                  gram(i, i) += 1e-12 * trace / m + 1e-300;
                gram.gauss_jordan();
                gram.vmult(gamma, right);
                for (unsigned int i = 0; i < m; ++i)
                  iterate.add(-gamma(i), image_differences[i]); // keeps the constraints: the differences satisfy them
              }
          }
      }

    Vector predicted(owned_dofs, communicator);
    if (history_length == 0)
      {
        predicted = state;
        predicted.add(dt, current.rate);
        return 0.5 * step_difference(p_new, predicted) / prm.time.tolerance;
      }
    const ExtrapolationEstimate estimate = extrapolation_estimate(dt, order);
    extrapolate(dt, estimate.weights.size() - 1, predicted);
    return estimate.factor * step_difference(p_new, predicted) / prm.time.tolerance;
  }


  template <int dim>
  typename ActiveFluidModel<dim>::ExtrapolationEstimate
  ActiveFluidModel<dim>::extrapolation_estimate(const double dt, const unsigned int order) const
  {
    const auto past = history_times();
    if (order >= 2 && history_length >= order)
      {
        // BDFq error constant (2/9, 3/22) dt^(q+1) against the extrapolation's
        // prod_(k=0..q) (dt - t_k) / (q+1)! through q + 1 past states, in units
        // of the (q+1)-th derivative.
        const double c_corrector = (order == 2 ? 2.0 / 9.0 : 3.0 / 22.0) * std::pow(dt, order + 1);
        double       c_predictor = 1;
        for (unsigned int k = 0; k <= order; ++k)
          c_predictor *= (dt - past[k]) / (k + 1);
        return {internal::lagrange_weights({past.begin(), past.begin() + order + 1}, dt),
                c_corrector / (c_corrector + c_predictor)};
      }
    return {internal::lagrange_weights({past.begin(), past.begin() + 2}, dt), 0.5};
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::adapt_mesh()
  {
    // Kelly indicator of p. The states of the integrator's history move to the
    // new mesh with p, so the multistep scheme continues at its order.
    const unsigned int n_states = std::min(history_length, prm.time.order()) + 1;
    std::vector<Vector> ghosted(n_states, Vector(owned_dofs, relevant_dofs, communicator));
    const Vector *states[] = {&state, &state_1, &state_2, &state_3};
    for (unsigned int k = 0; k < n_states; ++k)
      ghosted[k] = *states[k];
    dealii::Vector<float> indicators(triangulation->n_active_cells());
    KellyErrorEstimator<dim>::estimate(*mapping, *dof_handler, QGauss<dim - 1>(prm.polarity_degree + 1), {},
                                       ghosted[0], indicators);
    parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
      *triangulation, indicators, prm.refinement.refine_fraction, prm.refinement.coarsen_fraction);
    if (prm.refinement.at_defects) // defect cores and their face neighbours: refined, never coarsened
      refine_marked_cells_and_neighbours(*triangulation, find_defects_of(state, false).core_cells);
    clamp_refinement_flags(*triangulation, prm.refinement.minimum_level, prm.refinement.maximum_level);
    parallel::distributed::SolutionTransfer<dim, Vector> transfer(*dof_handler);
    std::vector<const Vector *> old_states;
    for (const Vector &v : ghosted)
      old_states.push_back(&v);
    triangulation->prepare_coarsening_and_refinement();
    transfer.prepare_for_coarsening_and_refinement(old_states);
    if (moving_mesh)
      moving_mesh->prepare_for_refinement();
    triangulation->execute_coarsening_and_refinement();
    if (moving_mesh)
      moving_mesh->finish_refinement();
    stokes->setup_dofs(time);
    stokes_matrix_current = false;
    setup_polarity_space();
    std::vector<Vector *> new_states;
    Vector *targets[] = {&state, &state_1, &state_2, &state_3};
    for (unsigned int k = 0; k < n_states; ++k)
      new_states.push_back(targets[k]);
    transfer.interpolate(new_states);
    for (Vector *v : new_states)
      {
        apply_strong_anchoring(*v);
        field_constraints.distribute(*v);
        renormalise(*v, nullptr);
      }
  }


  template <int dim>
  Defects<dim>
  ActiveFluidModel<dim>::find_defects_of(const Vector &p, const bool trace_lines) const
  {
    Vector ghosted(owned_dofs, relevant_dofs, communicator);
    ghosted = p;
    return find_defects(*dof_handler, ghosted, trace_lines, communicator);
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::write_output(const double t, RunContext &context)
  {
    if (!field_output.enabled())
      return;
    // The fields on the output are those of the state p^n.
    Vector p(owned_dofs, relevant_dofs, communicator);
    p = state;
    DataOut<dim> data_out;
    data_out.attach_triangulation(*triangulation);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector_kind(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    if (field_output.wants("polarity"))
      data_out.add_data_vector(*dof_handler, p, std::vector<std::string>(dim, "polarity"), vector_kind);
    VectorMagnitude<dim> magnitude("polarity_magnitude");
    if (field_output.wants("polarity magnitude"))
      data_out.add_data_vector(*dof_handler, p, magnitude);
    if (field_output.wants("molecular field"))
      data_out.add_data_vector(*dof_handler, molecular_field, std::vector<std::string>(dim, "molecular_field"),
                               vector_kind);
    internal::FrankEnergyDensity<dim> frank(prm.physics.frank);
    if (field_output.wants("frank energy"))
      data_out.add_data_vector(*dof_handler, p, frank);
    std::vector<std::string> flow_names(dim, "velocity");
    flow_names.emplace_back("pressure");
    auto flow_kind = vector_kind;
    flow_kind.push_back(DataComponentInterpretation::component_is_scalar);
    if (!field_output.wants("velocity"))
      std::fill(flow_names.begin(), flow_names.begin() + dim, "unused_velocity");
    if (!field_output.wants("pressure"))
      flow_names.back() = "unused_pressure";
    const auto &flow = stokes->solution();
    if (field_output.wants("velocity") || field_output.wants("pressure"))
      data_out.add_data_vector(stokes->get_dof_handler(), flow, flow_names, flow_kind);
    Vorticity<dim>  vorticity;
    StrainRate<dim> strain_rate;
    if (field_output.wants("vorticity"))
      data_out.add_data_vector(stokes->get_dof_handler(), flow, vorticity);
    if (field_output.wants("strain rate"))
      data_out.add_data_vector(stokes->get_dof_handler(), flow, strain_rate);
    if (polymer && field_output.wants("polymer stress"))
      polymer->add_to_output(data_out);
    dealii::Vector<float> partition(triangulation->n_active_cells());
    if (field_output.wants("partition"))
      {
        partition = Utilities::MPI::this_mpi_process(communicator);
        data_out.add_data_vector(partition, "partition");
      }
    data_out.build_patches(*mapping, field_output.patch_subdivisions(prm.velocity_degree),
                           DataOut<dim>::curved_inner_cells);
    if (field_output.wants("defects"))
      {
        const Defects<dim> defects = find_defects(*dof_handler, p, true, communicator);
        std::ostringstream name;
        name << "defects/defects-" << std::setw(5) << std::setfill('0') << field_output.frame_number()
             << (dim == 2 ? ".txt" : ".vtp");
        const std::filesystem::path file = context.output_path(name.str());
        if (context.is_root())
          write_defects(file, defects, t);
      }
    field_output.write(data_out, t, context);
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::report_startup(std::ostream &log) const
  {
    const auto &physics = prm.physics;
    log << "  active polar fluid, " << dim << "D: mesh " << mesh.description() << ", "
        << triangulation->n_global_active_cells() << " cells; p Q" << prm.polarity_degree << " ("
        << dof_handler->n_dofs() << " DoFs), v/Pi Q" << prm.velocity_degree << "/Q" << prm.velocity_degree - 1
        << " (" << stokes->n_dofs() << " DoFs)\n  terms: viscous (eta " << physics.eta << "), Frank ("
        << (dim == 2 ? "Ks, Kb = " + std::to_string(physics.frank.splay) + ", " + std::to_string(physics.frank.bend)
                     : "Ks, Kt, Kb = " + std::to_string(physics.frank.splay) + ", " +
                         std::to_string(physics.frank.twist) + ", " + std::to_string(physics.frank.bend))
        << "), rotational viscosity gamma " << physics.gamma << ", antisymmetric and Ericksen stress ("
        << (prm.ericksen_as_body_force ? "as the body force -(grad p)^T h" : "as a stress") << ")";
    if (physics.nu != 0)
      log << ", flow alignment nu " << physics.nu << " with implicit anisotropic viscosity gamma nu^2 = "
          << physics.anisotropic_viscosity();
    if (physics.active())
      log << ", activity zeta_eff = zeta + nu gamma lambda = " << physics.zeta_eff() << " times dmu";
    else
      log << "; passive";
    if (physics.external_force)
      log << ", external force";
    if (physics.polarity_source)
      log << ", polarity source";
    if (polymer)
      log << ", upper-convected Maxwell stress (eta_p " << physics.polymer.viscosity << ", tau "
          << physics.polymer.relaxation_time << "; SBDF2 with the flow of each new state)";
    if (moving_mesh)
      log << "\n  moving mesh (ALE, p transported with v - w): " << prm.moving_mesh.description();
    log << "\n  polarity boundaries:";
    if (prm.polarity_bc.strong.empty() && prm.polarity_bc.weak.empty())
      log << " none anchored";
    for (const auto &[id, kind] : prm.polarity_bc.strong)
      log << " " << id << " strong";
    for (const auto &[id, kind] : prm.polarity_bc.weak)
      log << " " << id << " weak (W " << prm.polarity_bc.weak_strength << ")";
    log << "; integrator "
        << (prm.time.imex()
              ? std::string(prm.time.order() == 3 ? "IMEX BDF3" : "IMEX BDF2") + " (implicit operator (1 + " + std::to_string(implicit_scale * prm.physics.gamma - 1) +
                  ") B/gamma, flow coupling " +
                  (prm.time.implicit_coupling ? "implicit: fixed point to " +
                                                  std::to_string(prm.time.coupling_tolerance) + " of the tolerance)"
                                              : "extrapolated)")
              : "explicit ABM2")
        << (prm.time.fixed_step ? ", fixed dt " : ", adaptive dt from ") << prm.time.initial_step;
    if (!prm.time.fixed_step)
      log << ", tolerance " << prm.time.tolerance;
    log << ", end time " << prm.time.end_time << "\n  Stokes: " << stokes_parameters.description(dim) << std::endl;
    if (Utilities::MPI::n_mpi_processes(communicator) > 1)
      {
        // The halo a vector update exchanges: per process, the DoFs it reads but does not own.
        auto spread = [&](const std::size_t owned, const std::size_t relevant) {
          const double ghosts = double(relevant - owned);
          return std::to_string(std::lround(Utilities::MPI::min(double(owned), communicator))) + "-" +
                 std::to_string(std::lround(Utilities::MPI::max(double(owned), communicator))) + " owned, " +
                 std::to_string(std::lround(Utilities::MPI::min(ghosts, communicator))) + "-" +
                 std::to_string(std::lround(Utilities::MPI::max(ghosts, communicator))) + " ghost";
        };
        std::size_t flow_owned = 0, flow_relevant = 0;
        for (unsigned int b = 0; b < stokes->owned_partitioning().size(); ++b)
          {
            flow_owned += stokes->owned_partitioning()[b].n_elements();
            flow_relevant += stokes->relevant_partitioning()[b].n_elements();
          }
        const std::string p_spread = spread(owned_dofs.n_elements(), relevant_dofs.n_elements());
        const std::string flow_spread = spread(flow_owned, flow_relevant);
        log << "  partition over " << Utilities::MPI::n_mpi_processes(communicator) << " processes, DoFs per process: p "
            << p_spread << "; v/Pi " << flow_spread << std::endl;
      }
  }


  template <int dim>
  std::vector<TrilinosWrappers::MPI::Vector *>
  ActiveFluidModel<dim>::checkpointed_vectors()
  {
    std::vector<Vector *> v = {&state,
                               &state_1,
                               &state_2,
                               &current.rate,
                               &current.explicit_part,
                               &current.assembled,
                               &previous.rate,
                               &previous.explicit_part,
                               &previous.assembled};
    if (prm.time.order() == 3)
      v.insert(v.end(), {&state_3, &previous_2.rate, &previous_2.explicit_part, &previous_2.assembled});
    for (Vector *x : v)
      if (x->size() != dof_handler->n_dofs())
        x->reinit(owned_dofs, communicator);
    return v;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::write_checkpoint(RunContext &context, const RunState &run_state)
  {
    const auto directory = checkpoint::write(context.output_directory(), run_state.step, communicator,
                                             [&](const std::filesystem::path &directory) {
                                               write_checkpoint_files(directory, context, run_state);
                                             });
    context.log() << "  checkpoint at t = " << time << ", step " << run_state.step << ": " << directory.string()
                  << std::endl;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::write_checkpoint_files(const std::filesystem::path &directory, RunContext &context,
                                                const RunState &run_state)
  {
    // FE vectors: deal.II's serialization with the triangulation (ghosted
    // copies, in the order of checkpointed_vectors(); then h; then v, Pi).
    if (moving_mesh) // first: read_checkpoint restores it first
      moving_mesh->prepare_for_serialization();
    std::vector<Vector> ghosted;
    ghosted.reserve(10);
    for (const Vector *x : checkpointed_vectors())
      ghosted.emplace_back(owned_dofs, relevant_dofs, communicator) = *x;
    ghosted.emplace_back(owned_dofs, relevant_dofs, communicator) = molecular_field;
    std::vector<const Vector *> polarity_vectors;
    for (const Vector &x : ghosted)
      polarity_vectors.push_back(&x);
    parallel::distributed::SolutionTransfer<dim, Vector> polarity_transfer(*dof_handler);
    polarity_transfer.prepare_for_serialization(polarity_vectors);
    using BlockVector = std::decay_t<decltype(stokes->solution())>;
    parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(stokes->get_dof_handler());
    // Gels: v^n and v^(n-1) (the same before the first step), then Sigma^n and Sigma^(n-1).
    std::vector<BlockVector> gel_flows;
    std::unique_ptr<SerializedVectors<dim, Vector>> polymer_vectors;
    if (polymer)
      {
        for (const BlockVector *v : {&current.flow, history_length > 0 ? &previous.flow : &current.flow})
          gel_flows.emplace_back(stokes->owned_partitioning(), stokes->relevant_partitioning(), communicator) = *v;
        flow_transfer.prepare_for_serialization(std::vector<const BlockVector *>{&gel_flows[0], &gel_flows[1]});
        polymer_vectors = polymer->prepare_checkpoint();
      }
    else
      flow_transfer.prepare_for_serialization(stokes->solution());
    triangulation->save((directory / "mesh").string());

    if (context.is_root())
      {
        checkpoint::verify_triangulation_data(directory / "mesh", triangulation->n_global_active_cells());
        // Scalars with 17 digits (exact round trip), the statistics table and the output index.
        write_file_atomically(directory / "state.txt", [&](std::ostream &out) {
          const Diagnostics &d = current.diagnostics;
          out << std::setprecision(17) << time << ' ' << dt_1 << ' ' << dt_2 << ' ' << history_length << ' '
              << total_rejected << ' ' << run_state.step << ' ' << run_state.dt << ' ' << run_state.next_output << ' '
              << run_state.previous_energy << ' ' << run_state.previous_rate << ' ' << run_state.wall_time << ' '
              << run_state.adapt_pending << ' ' << run_state.last_error << ' ' << run_state.previous_energy_defined
              << '\n'
              << d.frank_energy << ' ' << d.kinetic_energy << ' ' << d.max_velocity << ' ' << d.elastic_dissipation
              << ' ' << d.viscous_dissipation << ' ' << d.active_power << ' ' << d.external_power << ' '
              << d.source_power << ' ' << d.stokes_iterations << ' ' << d.wall_friction_dissipation;
          if (prm.time.order() == 3)
            out << ' ' << dt_3;
          out << ' ' << (implicit_preconditioner ? preconditioner_factor : -1.);
          out << '\n';
        });
        write_file_atomically(directory / "statistics.txt", [&](std::ostream &out) { context.statistics().save(out); });
        write_file_atomically(directory / "output.txt", [&](std::ostream &out) { field_output.save(out); });
        write_fingerprint(directory / "parameters.txt", prm.fingerprint);
      }
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::read_checkpoint(const std::filesystem::path &directory, RunContext &context,
                                         RunState &run_state)
  {
    std::ifstream in(directory / "state.txt");
    Diagnostics  &d = current.diagnostics;
    in >> time >> dt_1 >> dt_2 >> history_length >> total_rejected >> run_state.step >> run_state.dt >>
      run_state.next_output >> run_state.previous_energy >> run_state.previous_rate >> run_state.wall_time >>
      run_state.adapt_pending >> run_state.last_error >> run_state.previous_energy_defined >> d.frank_energy >> d.kinetic_energy >> d.max_velocity >> d.elastic_dissipation >>
      d.viscous_dissipation >> d.active_power >> d.external_power >> d.source_power >> d.stokes_iterations >>
      d.wall_friction_dissipation;
    if (prm.time.order() == 3)
      in >> dt_3;
    double saved_preconditioner_factor = -1;
    in >> saved_preconditioner_factor;
    if (!in)
      throw std::runtime_error("the checkpoint " + directory.string() + " is unreadable (state.txt)");

    triangulation->load((directory / "mesh").string());
    checkpoint::verify_triangulation_data(directory / "mesh", triangulation->n_global_active_cells());
    if (moving_mesh) // the geometry, before anything is assembled on it
      moving_mesh->deserialize();
    stokes->setup_dofs(time);
    setup_polarity_space();
    std::vector<Vector *> targets = checkpointed_vectors();
    Vector                h(owned_dofs, communicator);
    targets.push_back(&h);
    parallel::distributed::SolutionTransfer<dim, Vector> polarity_transfer(*dof_handler);
    polarity_transfer.deserialize(targets);
    molecular_field = h;
    polarity        = state;
    using BlockVector = std::decay_t<decltype(stokes->solution())>;
    BlockVector flow(stokes->owned_partitioning(), communicator);
    parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(stokes->get_dof_handler());
    if (polymer)
      {
        // v^n, v^(n-1), Sigma^n, Sigma^(n-1); the Maxwell loads of both states from them.
        BlockVector flow_1(stokes->owned_partitioning(), communicator);
        std::vector<BlockVector *> flows = {&flow, &flow_1};
        flow_transfer.deserialize(flows);
        polymer->load_checkpoint(communicator);
        // Ghosted, as the solver's solution they were copied from.
        for (auto [target, source] : {std::pair{&current.flow, &flow}, std::pair{&previous.flow, &flow_1}})
          {
            target->reinit(stokes->owned_partitioning(), stokes->relevant_partitioning(), communicator);
            *target = *source;
          }
        current.polymer_moments =
          polymer->assemble_load(stokes->get_dof_handler(), current.flow, current.polymer_load);
        if (history_length > 0)
          previous.polymer_moments =
            polymer->assemble_load(stokes->get_dof_handler(), previous.flow, previous.polymer_load, true);
      }
    else
      flow_transfer.deserialize(flow);
    stokes->set_solution(flow);
    if (moving_mesh) // the step's mesh velocity from the flow it was taken from
      moving_mesh->compute_velocity(time, stokes->get_dof_handler(), stokes->solution(), true);
    surface_tension_step = dt_1; // as after the last accepted step
    // The assembled (dual) vectors hold a periodic pair's sum at the master
    // DoF of the constraints they were assembled with; the loaded mesh may
    // number the DoFs so that the other copy is the master: condense them
    // again (no change where the constraints are the same).
    for (Vector *x : {&current.explicit_part, &current.assembled, &previous.explicit_part, &previous.assembled,
                      &previous_2.explicit_part, &previous_2.assembled})
      if (x->size() > 0)
      {
        Vector ghosted(owned_dofs, relevant_dofs, communicator);
        ghosted = *x;
        increment_constraints.condense(ghosted, *x);
      }
    stokes_matrix_current = false;
    if (saved_preconditioner_factor > 0) // the hierarchy the uninterrupted run iterates with
      build_implicit_preconditioner(saved_preconditioner_factor);

    std::ifstream statistics(directory / "statistics.txt"), output(directory / "output.txt");
    context.statistics().restore(statistics);
    field_output.restore(output, context);
    context.log() << "  resumed from the checkpoint " << directory.string() << " at t = " << time << ", step "
                  << run_state.step << std::endl;
  }


  template <int dim>
  void
  ActiveFluidModel<dim>::run(RunContext &context)
  {
    std::ostream &log = context.log();
    communicator      = context.communicator();
    triangulation     = std::make_unique<parallel::distributed::Triangulation<dim>>(
      communicator, parallel_consistent_smoothing<dim>());
    // A checkpoint's refinement is loaded onto the coarse mesh.
    if (resume_from)
      mesh.create_coarse(*triangulation);
    else
      mesh.create(*triangulation);
    reference_mapping = std::make_unique<MappingQ<dim>>(mesh.mapping_degree(prm.velocity_degree));
    mapping           = reference_mapping.get();
    if (prm.moving_mesh.enabled())
      {
        moving_mesh = std::make_unique<MovingMesh<dim>>(*triangulation, *reference_mapping,
                                                        mesh.mapping_degree(prm.velocity_degree), prm.moving_mesh);
        moving_mesh->setup(prm.time.start_time);
        mapping = &moving_mesh->mapping();
      }
    stokes  = std::make_unique<StokesSolver<dim>>(*triangulation, *mapping, prm.velocity_degree, velocity_bc,
                                                 mesh.periodic_pairs(), stokes_parameters);
    fe          = std::make_unique<FESystem<dim>>(FE_Q<dim>(prm.polarity_degree), dim);
    dof_handler = std::make_unique<DoFHandler<dim>>(*triangulation);

    if (prm.initial.file)
      {
        // The file's field on this mesh: its (global) bounding box is the
        // period of the periodic directions.
        Point<dim> lo, hi;
        for (unsigned int d = 0; d < dim; ++d)
          {
            lo[d] = std::numeric_limits<double>::max();
            hi[d] = -lo[d];
          }
        for (const auto &cell : triangulation->active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lo[d] = std::min(lo[d], cell->vertex(v)[d]);
                  hi[d] = std::max(hi[d], cell->vertex(v)[d]);
                }
        for (unsigned int d = 0; d < dim; ++d)
          {
            lo[d] = Utilities::MPI::min(lo[d], communicator);
            hi[d] = Utilities::MPI::max(hi[d], communicator);
          }
        std::array<bool, dim> periodic{};
        for (const PeriodicPair &pair : mesh.periodic_pairs())
          periodic[pair.direction] = true;
        prm.initial.from_file = prm.initial.file->bind(BoundingBox<dim>(std::make_pair(lo, hi)), periodic);
        log << "  initial polarity from " << prm.initial.file->description() << std::endl;
      }

    RunState run_state;
    if (prm.physics.polymer.enabled())
      {
        polymer = std::make_unique<MaxwellStress<dim>>(*triangulation, *mapping, prm.polarity_degree,
                                                       prm.velocity_degree + 1, mesh.periodic_pairs(),
                                                       prm.physics.polymer.viscosity,
                                                       prm.physics.polymer.relaxation_time,
                                                       "Active fluid/Physics/Initial polymer stress",
                                                       prm.physics.polymer.initial_stress);
      }
    if (resume_from)
      read_checkpoint(*resume_from, context, run_state);
    else
      {
        time = prm.time.start_time;
        stokes->setup_dofs(time);
        setup_polarity_space();
        if (polymer)
          polymer->setup(communicator);
        // Initial polarity at the nodes, then the anchoring values.
        struct Initial : public Function<dim>
        {
          const InitialPolarity<dim> &initial;
          explicit Initial(const InitialPolarity<dim> &initial)
            : Function<dim>(dim)
            , initial(initial)
          {}
          void
          vector_value(const Point<dim> &x, dealii::Vector<double> &value) const override
          {
            const Tensor<1, dim> p = initial.value(x);
            for (unsigned int d = 0; d < dim; ++d)
              value[d] = p[d];
          }
        } initial(prm.initial);
        VectorTools::interpolate(*mapping, *dof_handler, initial, state);
        apply_strong_anchoring(state);
        field_constraints.distribute(state);
      }
    report_startup(log);

    Statistics &stats = context.statistics();
    Progress    progress(log, time, prm.time.end_time);
    Timer       wall;
    unsigned int &step = run_state.step, rejected_in_a_row = 0;
    progress.set_step_budget(step, std::max(step, prm.time.maximum_steps));
    double       &dt = run_state.dt, &next_output = run_state.next_output;
    double       &previous_energy = run_state.previous_energy, &previous_rate = run_state.previous_rate;
    const double  wall_before = run_state.wall_time;
    const bool    imex        = prm.time.imex();
    const bool    third_order = prm.time.order() == 3;
    double        renormalisation_change = 0; // F(renormalised p) - F(p) of the last step, to first order
    bool         &previous_energy_defined = run_state.previous_energy_defined;

    // The moving mesh's quality, computed once per mesh position.
    typename MovingMesh<dim>::Quality mesh_quality;
    if (moving_mesh)
      mesh_quality = moving_mesh->quality();
    auto record = [&](const double step_dt, const double error) {
      const Diagnostics &d = current.diagnostics;
      stats.add("Step", step);
      stats.add("Time", time);
      stats.add("dt", step_dt);
      stats.add("Error estimate", error);
      stats.add("Rejected steps", total_rejected);
      stats.add("Frank energy", d.frank_energy);
      stats.add("Kinetic energy", d.kinetic_energy);
      stats.add("Max velocity", d.max_velocity);
      stats.add("Elastic dissipation", d.elastic_dissipation);
      stats.add("Viscous dissipation", d.viscous_dissipation);
      stats.add("Active power", d.active_power);
      if (prm.physics.external_force)
        stats.add("External power", d.external_power);
      if (prm.physics.polarity_source)
        stats.add("Polarity source power", d.source_power);
      if (velocity_bc.has_wall_friction())
        stats.add("Wall friction dissipation", d.wall_friction_dissipation);
      // A gel stores the Maxwell elastic energy F_p too (fem/maxwell_stress.h):
      // d(F + F_p)/dt = (the viscous fluid's rate) - the polymer's relaxation dissipation.
      const auto  &m            = current.polymer_moments;
      const bool   with_polymer = polymer && m.energy_defined;
      const double energy       = d.frank_energy + (with_polymer ? m.elastic_energy : 0.);
      const double rate         = d.energy_rate() - (with_polymer ? m.relaxation_dissipation : 0.);
      const double residual =
        step > 0 ? energy_balance_residual(energy, previous_energy, rate, previous_rate, step_dt,
                                           {d.elastic_dissipation, d.viscous_dissipation, d.wall_friction_dissipation,
                                            d.active_power, with_polymer ? m.relaxation_dissipation : 0.})
                 : 0.;
      if (polymer)
        m.add_to(stats);
      add_energy_balance(stats, residual, !polymer || with_polymer, previous_energy_defined);
      stats.add("Polarity power", d.polarity_power);
      stats.add("Tangent projection power", d.projection_power);
      stats.add("Renormalisation energy change", renormalisation_change);
      stats.add("Stokes iterations", d.stokes_iterations);
      if (prm.time.implicit_coupling)
        stats.add("Coupling iterations", double(step_dt > 0 ? coupling_iterations : 0));
      // Renormalisation leaves melted defect cores as they are; every other
      // independent node is unit. Hanging nodes interpolate their parents.
      {
        double       min_norm   = std::numeric_limits<double>::max(), off_unit = 0;
        unsigned int core_nodes = 0;
        for (const auto &node : nodes)
          {
            if (field_constraints.is_constrained(node[0]))
              continue;
            double s = 0;
            for (unsigned int c = 0; c < dim; ++c)
              s += state[node[c]] * state[node[c]];
            const double norm = std::sqrt(s);
            min_norm          = std::min(min_norm, norm);
            if (norm < melted_core_length)
              ++core_nodes;
            else
              off_unit = std::max(off_unit, std::abs(norm - 1));
          }
        stats.add("Min nodal |p|", Utilities::MPI::min(min_norm, communicator));
        stats.add("Core nodes", double(Utilities::MPI::sum(core_nodes, communicator)));
        stats.add("Max nodal ||p| - 1| outside cores", Utilities::MPI::max(off_unit, communicator));
      }
      if (prm.postprocessors.mode)
        stats.add("Mode amplitude", d.mode_amplitude);
      if (prm.postprocessors.rotation)
        stats.add("Angular velocity", d.angular_velocity);
      if (prm.postprocessors.exact_velocity)
        {
          stats.add("Velocity error", d.velocity_error);
          stats.add("Velocity H1 error", d.velocity_h1_error);
        }
      if (prm.postprocessors.exact_polarity)
        {
          stats.add("Polarity error", d.polarity_error);
          stats.add("Polarity H1 error", d.polarity_h1_error);
        }
      const bool defect_levels = prm.refinement.at_defects || (prm.postprocessors.defects && prm.refinement.every > 0);
      if (prm.postprocessors.defects || defect_levels)
        {
          // One search serves both: the counts (lines traced) and the levels of the core cells.
          const Defects<dim> defects = find_defects_of(state, prm.postprocessors.defects);
          if (prm.postprocessors.defects)
            {
              if constexpr (dim == 2)
                stats.add("Defects", double(defects.points.size()));
              else
                {
                  stats.add("Defect line faces", defects.pierced_faces);
                  stats.add("Defect lines", double(defects.lines.size()));
                  stats.add("Defect line length", defects.line_length());
                }
            }
          if (defect_levels)
            {
              int level = std::numeric_limits<int>::max();
              for (const auto &cell : triangulation->active_cell_iterators())
                if (cell->is_locally_owned() && defects.core_cells[cell->active_cell_index()])
                  level = std::min(level, cell->level());
              level = Utilities::MPI::min(level, communicator);
              stats.add("Min level at defects", level == std::numeric_limits<int>::max() ? -1. : double(level));
            }
        }
      if (moving_mesh)
        {
          stats.add("Volume", mesh_quality.volume);
          stats.add("Min Jacobian ratio", mesh_quality.minimum_jacobian_ratio);
          stats.add("Max distortion", mesh_quality.maximum_distortion);
          if (prm.moving_mesh.surface_mode > 0)
            {
              const auto [a, b] = moving_mesh->surface_mode(prm.moving_mesh.surface_mode);
              stats.add("Surface mode cos", a);
              stats.add("Surface mode sin", b);
            }
        }
      stats.add("Cells", double(triangulation->n_global_active_cells()));
      stats.add("Wall time", wall_before + wall.wall_time());
      stats.end_row();
      previous_energy = energy;
      previous_rate   = rate;
    };
    // Mesh adaptation every N steps; the previous evaluation is needed on the new mesh too.
    auto adapt = [&]() {
      adapt_mesh();
      if (history_length > 0)
        evaluate(state_1, time - dt_1, imex, previous);
      if (third_order && history_length > 1)
        evaluate(state_2, time - dt_1 - dt_2, imex, previous_2);
      evaluate(state, time, imex, current, true);
    };
    const auto &checkpoints     = prm.checkpoint;
    unsigned int last_checkpoint = resume_from ? step : std::numeric_limits<unsigned int>::max();
    double       last_checkpoint_wall = 0;
    auto         save = [&](const bool adapt_pending) {
      run_state.wall_time     = wall_before + wall.wall_time();
      run_state.adapt_pending = adapt_pending;
      write_checkpoint(context, run_state);
      last_checkpoint      = step;
      last_checkpoint_wall = wall.wall_time();
    };

    if (!resume_from)
      {
        dt          = prm.time.initial_step;
        next_output = time + prm.output_interval;
        evaluate(state, time, imex, current, true);
        record(0, 0);
        write_output(time, context);
      }
    else if (run_state.adapt_pending)
      adapt(); // as the uninterrupted run did after this step

    const double end = prm.time.end_time;
    while (time < end * (1 - 1e-12) && step < prm.time.maximum_steps)
      {
        dt = std::min({dt, prm.time.maximum_step, end - time});
        surface_tension_step = dt;
        Vector       p_new(owned_dofs, communicator);
        const bool   extrapolated_start = imex && prm.time.fixed_step && prm.time.order() == 3 &&
                                        history_length == 0 && !moving_mesh;
        double error = extrapolated_start ? attempt_extrapolated_start(dt, p_new)
                       : imex             ? attempt_bdf(dt, p_new)
                                          : attempt_abm2(dt, p_new);
        const double exponent = 1.0 / (attempt_order + 1);
        // A gel's stress follows the flow of the new state. With the adaptive
        // step its error joins that of p, so the new state (renormalised, with
        // its flow and stress) is evaluated, into `trial`, before the step is accepted.
        auto prepare_polymer_step = [&] { // SBDF2 weights of the step (SBDF1 for the first)
          const bool   second = history_length > 0;
          const double w      = second ? dt / dt_1 : 0;
          polymer->prepare_step(second ? (1 + 2 * w) / (1 + w) : 1, second ? 1 + w : 1, second ? w * w / (1 + w) : 0,
                                w, dt, current.polymer_load, second ? previous.polymer_load : current.polymer_load);
        };
        Vector     raw(p_new); // before renormalisation
        const bool candidate_evaluated = polymer && !prm.time.fixed_step && error <= 1;
        if (candidate_evaluated)
          {
            Assert(!moving_mesh && imex, ExcInternalError()); // refused with gels
            renormalise(p_new, &state);
            prepare_polymer_step();
            evaluate(p_new, time + dt, imex, trial, true);
            if (history_length >= 1)
              {
                const ExtrapolationEstimate estimate = extrapolation_estimate(dt, attempt_order);
                error = std::max(error, estimate.factor * polymer->extrapolation_distance(estimate.weights) /
                                          prm.time.tolerance);
              }
            if (!(error <= 1))
              polymer->undo_step();
          }
        if (!prm.time.fixed_step && !(error <= 1))
          {
            ++total_rejected;
            ++rejected_in_a_row;
            const double shrink = std::isfinite(error) ? std::max(0.2, 0.9 * std::pow(error, -exponent)) : 0.25;
            log << "  step " << step + 1 << " at t = " << time << " rejected: dt " << dt
                << (std::isfinite(error)  ? ", error/tolerance " + std::to_string(error)
                    : attempt_note.empty() ? ", non-finite state"
                                           : ", " + attempt_note)
                << "; retrying with dt " << dt * shrink << std::endl;
            dt *= shrink;
            if (dt < prm.time.minimum_step || rejected_in_a_row > 30)
              {
                std::ostringstream why;
                why << "the time step fell below " << prm.time.minimum_step << " at t = " << time
                    << " (last error/tolerance " << error << "). The polarity changes faster than the "
                    << "integrator can follow: activity far above the instability threshold, a mesh too "
                    << "coarse for the defect cores, or a tolerance too tight. The last good state is in the output.";
                write_output(time, context);
                throw std::runtime_error(why.str());
              }
            continue;
          }
        if (!std::isfinite(error))
          throw std::runtime_error(
            "at t = " + std::to_string(time) + " with the fixed time step " + std::to_string(dt) + ", " +
            (attempt_note.empty() ? "the polarity became non-finite; use a smaller step"
                                  : attempt_note + "; use a smaller step, more 'Coupling iterations'") +
            " or the adaptive integrator");
        const bool after_rejection = rejected_in_a_row > 0;
        rejected_in_a_row          = 0;
        if (!candidate_evaluated)
          renormalise(p_new, &state);
        raw -= p_new;
        if (third_order)
          {
            state_3 = state_2;
            dt_3    = dt_2;
            std::swap(previous_2, previous);
          }
        if (polymer && !candidate_evaluated)
          prepare_polymer_step();
        state_2 = state_1;
        state_1 = state;
        state   = p_new;
        dt_2    = dt_1;
        dt_1    = dt;
        time += dt;
        ++step;
        ++history_length;
        std::swap(previous, current);
        if (moving_mesh)
          {
            moving_mesh->advance(time - dt, dt);
            follow_moving_mesh();
            mesh_quality = moving_mesh->quality();
            if (const std::string degraded = prm.moving_mesh.degradation(mesh_quality.minimum_jacobian_ratio,
                                                                         mesh_quality.maximum_distortion);
                !degraded.empty())
              throw std::runtime_error("the moving mesh degraded at t = " + std::to_string(time) + ": " + degraded +
                                       "; the last frame written is the last valid state");
          }
        if (candidate_evaluated)
          std::swap(current, trial);
        else
          evaluate(state, time, imex, current, true);
        renormalisation_change = raw * molecular_field_load;
        if (!std::isfinite(current.diagnostics.frank_energy) || !std::isfinite(current.diagnostics.max_velocity))
          throw std::runtime_error("the flow or the elastic energy became non-finite at t = " + std::to_string(time));
        record(dt, prm.time.fixed_step ? 0 : error);

        const bool last = time >= end * (1 - 1e-12) || step == prm.time.maximum_steps;
        if (last || prm.output_interval == 0 || time >= next_output * (1 - 1e-12))
          {
            write_output(time, context);
            if (prm.output_interval > 0)
              while (next_output <= time * (1 + 1e-12))
                next_output += prm.output_interval;
          }
        progress.report(step, time, dt, last);

        if (!prm.time.fixed_step)
          {
            // I control: (1/error)^(1/(q+1)). PI control (Gustafsson): (1/error)^(0.7/(q+1))
            // (last error)^(0.4/(q+1)), which damps the accept/reject cycles of an
            // I controller where the error estimate jumps with dt (a stability
            // boundary of the explicit part). No growth right after a rejection.
            const double e      = std::max(error, 1e-10);
            const bool   pi     = prm.time.pi_control && run_state.last_error > 0;
            const double factor = pi ? 0.9 * std::pow(e, -0.7 * exponent) * std::pow(run_state.last_error, 0.4 * exponent)
                                     : 0.9 * std::pow(e, -exponent);
            dt *= std::min(after_rejection ? 1.0 : 2.0, std::max(0.2, factor));
            run_state.last_error = e;
          }
        const bool adaptation_due = prm.refinement.every > 0 && step % prm.refinement.every == 0;
        if (adaptation_due && !last)
          adapt();
        // Checkpoints after the step is complete.
        if (checkpoints.due(step, wall.wall_time() - last_checkpoint_wall, communicator))
          save(adaptation_due && last);
      }
    // A final checkpoint, from which a run with a later end time continues.
    if (checkpoints.enabled() && last_checkpoint != step)
      save(prm.refinement.every > 0 && step > 0 && step % prm.refinement.every == 0);
    log << "  " << step << " steps (" << total_rejected << " rejected), final dt " << dt_1 << ", F "
        << current.diagnostics.frank_energy << ", max |v| " << current.diagnostics.max_velocity << std::endl;
    stats.write_csv(context.output_directory() / "statistics.csv");
    if (!field_output.enabled())
      context.set_main_result("statistics.csv");
  }
} // namespace topofem
