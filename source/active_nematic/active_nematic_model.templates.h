#pragma once
// Implementation of the active nematic; instantiated in active_nematic_model_2d.cc
// and _3d.cc. See active_nematic_model.h for the equations and discretisation.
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
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/fem/dof_numbering.h>
#include <topofem/active_nematic/active_nematic_model.h>
#include <topofem/fem/maxwell_stress.h>
#include <topofem/active_nematic/disclination_lines.h>
#include <topofem/active_nematic/nematic_defects.h>
#include <topofem/active_nematic/parameters.h>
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
#include <topofem/fem/serialized_vectors.h>
#include <topofem/mesh/mesh.h>
#include <topofem/stokes/stokes_solver.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

namespace topofem
{
  using namespace dealii;

  namespace internal
  {
    // Derived fields of the Q coordinates for the output: the scalar order S,
    // the director (leading eigenvector), the free-energy density.
    template <int dim>
    class NematicFields : public DataPostprocessor<dim>
    {
    public:
      NematicFields(const NematicPhysics &physics, const bool order, const bool director, const bool energy)
        : physics(physics)
        , order(order)
        , director(director)
        , energy(energy)
      {}
      void
      evaluate_vector_field(const DataPostprocessorInputs::Vector<dim> &in,
                            std::vector<dealii::Vector<double>>        &out) const override
      {
        constexpr unsigned int nc = nematic::n_components<dim>();
        for (unsigned int q = 0; q < in.solution_values.size(); ++q)
          {
            std::array<double, nc>          coordinates;
            std::array<Tensor<1, dim>, nc> gradients;
            for (unsigned int a = 0; a < nc; ++a)
              {
                coordinates[a] = in.solution_values[q](a);
                gradients[a]   = in.solution_gradients[q][a];
              }
            const Tensor<2, dim> Q = nematic::tensor<dim>(coordinates);
            unsigned int         k = 0;
            if (order)
              out[q](k++) = nematic::scalar_order<dim>(scalar_product(Q, Q));
            if (director)
              {
                const auto eigen = eigenvectors(symmetrize(Q));
                for (unsigned int d = 0; d < dim; ++d)
                  out[q](k++) = eigen[0].second[d];
              }
            if (energy)
              {
                double elastic = 0;
                for (unsigned int a = 0; a < nc; ++a)
                  elastic += 0.5 * physics.L1 * (gradients[a] * gradients[a]);
                if (physics.L2 != 0)
                  elastic += 0.5 * physics.L2 * divergence_of(gradients).norm_square();
                out[q](k++) = physics.bulk.energy_density(Q) + elastic;
              }
          }
      }
      std::vector<std::string>
      get_names() const override
      {
        std::vector<std::string> names;
        if (order)
          names.emplace_back("order");
        if (director)
          names.insert(names.end(), dim, "director");
        if (energy)
          names.emplace_back("free_energy");
        return names;
      }
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
      get_data_component_interpretation() const override
      {
        std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds;
        if (order)
          kinds.push_back(DataComponentInterpretation::component_is_scalar);
        if (director)
          kinds.insert(kinds.end(), dim, DataComponentInterpretation::component_is_part_of_vector);
        if (energy)
          kinds.push_back(DataComponentInterpretation::component_is_scalar);
        return kinds;
      }
      UpdateFlags
      get_needed_update_flags() const override
      {
        return update_values | update_gradients;
      }

      // div Q from the gradients of the coordinates.
      static Tensor<1, dim>
      divergence_of(const std::array<Tensor<1, dim>, nematic::n_components<dim>()> &gradients)
      {
        Tensor<1, dim> div;
        for (unsigned int a = 0; a < nematic::n_components<dim>(); ++a)
          div += nematic::basis<dim>()[a] * gradients[a];
        return div;
      }

    private:
      const NematicPhysics physics;
      const bool           order, director, energy;
    };
  } // namespace internal

  template <int dim>
  class ActiveNematicModel : public Model
  {
  public:
    using Vector                       = TrilinosWrappers::MPI::Vector;
    using BlockVector                  = TrilinosWrappers::MPI::BlockVector;
    static constexpr unsigned int nc   = nematic::n_components<dim>();

    void
    parse_parameters(ParameterHandler &prm) override;
    void
    run(RunContext &context) override;

  private:
    struct Diagnostics
    {
      double free_energy = 0, kinetic_energy = 0, max_velocity = 0, mean_order = 0;
      double relaxational_dissipation = 0, viscous_dissipation = 0, active_power = 0;
      // 2 eta int |D|^2; viscous_dissipation adds a gel's implicit polymer part b eta_p.
      double solvent_dissipation       = 0;
      double wall_friction_dissipation = 0; // beta int |v_t|^2 on Navier-slip walls
      // int H : (-(v.grad)Q + S(grad v, Q)): by the momentum equation tested
      // with v_h it equals viscous dissipation - active power, exactly (to the
      // Stokes tolerance) for the discrete fields.
      double coupling_power = 0;
      // Domain means of the solvent shear stress 2 eta D_xy and of the shear rate 2 D_xy.
      double mean_solvent_shear_stress = 0, mean_shear_rate = 0;
      unsigned int stokes_iterations = 0;
      double
      energy_rate() const
      {
        return -relaxational_dissipation - solvent_dissipation - wall_friction_dissipation + active_power;
      }
    };
    // At a state q: H, the flow, and the explicit load of the Q equation.
    struct Evaluation
    {
      Vector      explicit_load; // (-(v.grad)Q + S(grad v, Q) + Gamma (-f'(Q) + s Q), phi) + anchoring
      Diagnostics diagnostics;
      Vector                                 polymer_load; // viscoelastic gels: the Maxwell stress's explicit load
      typename MaxwellStress<dim>::Moments polymer_moments;
      BlockVector                            flow; // gels: the flow of this state (checkpoints keep both)
    };

    void
    setup_space();
    void
    assemble_constant_matrices();
    void
    build_implicit_matrix(double factor);
    void
    local_matrices(const typename DoFHandler<dim>::active_cell_iterator &cell, FEValues<dim> &values,
                   FEFaceValues<dim> &face_values, FullMatrix<double> &cell_mass, FullMatrix<double> &cell_elastic,
                   dealii::Vector<double> &cell_anchoring) const;
    // Calls add(dofs, cell mass, cell elastic operator, cell anchoring load) for every owned cell.
    template <typename Add>
    void
    for_each_cell_matrix(const Add &add) const;
    Tensor<2, dim>
    anchored_tensor(Anchoring kind, const Point<dim> &x, const Tensor<1, dim> &normal) const;
    void
    apply_strong_anchoring(Vector &q) const;
    void
    compute_molecular_field(const Vector &q);
    void
    solve_flow(Diagnostics &diagnostics);
    void
    assemble_explicit_load(Evaluation &e);
    // `saved_flow`: a resumed gel's flow of q from the checkpoint, used instead
    // of a Stokes solve, with the Maxwell stress of the same step (Sigma^(n-1)
    // if `previous`, else Sigma^n).
    void
    evaluate(const Vector &q, Evaluation &e, double time, const BlockVector *saved_flow = nullptr,
             bool previous = false);
    void
    write_output(double time, RunContext &context);
    // Kelly on Q (and the defect cells), then the states move to the new mesh
    // (the first is the present one); the spaces and matrices are set up again.
    // A gel's stresses move with them, and `gel_flows` (v^n, v^(n-1)) too.
    void
    adapt_mesh(const std::vector<Vector *> &states, double time, std::vector<BlockVector> *gel_flows);
    void
    report_startup(std::ostream &log) const;
    std::array<double, 2>
    periods() const;

    // The loop variables of run() that a checkpoint keeps.
    struct RunState
    {
      unsigned int step = 0, history = 0, rejected = 0; // history: accepted steps since the start
      double       time = 0, dt = 0, dt_1 = 0, dt_2 = 0;
      double       previous_energy = 0, previous_rate = 0, next_output = 0;
      double       wall_time     = 0;     // of the run up to the checkpoint
      bool         adapted       = false; // the mesh was adapted after the last step
      bool         adapt_pending = false; // the last step skipped a due mesh adaptation (the run's last)
      bool         previous_energy_defined = true; // gels: F_p existed at the last row
      std::vector<NematicDefectPoint> last_defects;
      std::ostringstream              defect_table; // defects.csv so far
      std::vector<DisclinationLine>   last_lines;   // 3D
      std::vector<DisclinationSegment> last_segments; // 3D
      std::ostringstream              line_table;   // 3D: disclination_lines.csv so far
      std::ostringstream              segment_table; // 3D: disclination_segments.csv so far
    };
    // Flags (by active cell index) of the owned cells holding a defect core (3D: a line); q ghosted.
    std::vector<bool>
    defect_core_cells(const Vector &q) const
    {
      if constexpr (dim == 2)
        return nematic_defect_cells(*dof_handler, q);
      else
        return disclination_cells(*dof_handler, q);
    }
    // 3D: disclination_lines.csv and disclination_segments.csv so far, into `directory`.
    static void
    write_line_tables(const std::filesystem::path &directory, const RunState &run);
    // Triangulation with q^n, q^(n-1), q^(n-2) and the flows (v^n; gels: v^n,
    // v^(n-1), Sigma^n, Sigma^(n-1), Sigma^(n-2)), the scalars (17 digits), the
    // defect tracker, the statistics table and the output index, into
    // <output>/checkpoint-<step>/, published atomically as <output>/checkpoint.
    void
    write_checkpoint(RunContext &context, const RunState &run, const std::vector<const Vector *> &states,
                     const std::vector<const BlockVector *> &flows);
    // The reverse, onto the coarse mesh; sets up the spaces. `flows`: the flows saved (none without flow).
    void
    read_checkpoint(const std::filesystem::path &directory, RunContext &context, RunState &run,
                    const std::vector<Vector *> &states, std::vector<BlockVector> &flows);
    // The cell quadrature shared by Q and the flow.
    QGauss<dim>
    cell_quadrature() const
    {
      return QGauss<dim>(prm.velocity_degree + 1);
    }

    ActiveNematicParameters<dim>    prm;
    Mesh<dim>                       mesh;
    VelocityBoundaryConditions<dim> velocity_bc;
    StokesSolverParameters          stokes_parameters;
    FieldOutput<dim>                field_output;
    double                          stabilisation = 0;          // s: Gamma s M implicit, Gamma s q explicit
    double                          backflow_stabilisation = 0; // s_b: Gamma s_b B implicit and explicit
    double                          order_runaway          = 0; // a larger max |Q_ij| stops the run

    MPI_Comm                                                   communicator;
    std::unique_ptr<parallel::distributed::Triangulation<dim>> triangulation;
    std::unique_ptr<MappingQ<dim>>                             mapping;
    std::unique_ptr<StokesSolver<dim>>                         stokes;
    std::unique_ptr<MaxwellStress<dim>>                        polymer; // viscoelastic gels only
    std::unique_ptr<FESystem<dim>>                             fe;
    std::unique_ptr<DoFHandler<dim>>                           dof_handler;
    IndexSet                                                   owned_dofs, relevant_dofs;
    AffineConstraints<double> field_constraints;     // hanging nodes, periodicity
    AffineConstraints<double> increment_constraints; // and zero on strongly anchored boundaries
    TrilinosWrappers::SparseMatrix mass, elastic_operator, implicit_matrix;
    std::unique_ptr<TrilinosWrappers::PreconditionJacobi> mass_preconditioner;
    std::unique_ptr<TrilinosWrappers::PreconditionAMG>    implicit_preconditioner;
    double                                                implicit_factor = -1; // alpha/(dt Gamma) of implicit_matrix
    Vector anchoring_load; // W oint_weak Q0 : phi
    Vector order_ghosted, molecular_field;
    bool   stokes_matrix_assembled = false;
    double assembled_polymer_viscosity = 0; // b eta_p in the assembled Stokes matrix
    // The checkpoint this run continues from (Resume), if any.
    std::optional<std::filesystem::path> resume_from;
  };


  template <int dim>
  void
  ActiveNematicModel<dim>::parse_parameters(ParameterHandler &handler)
  {
    mesh.parse_parameters(handler);
    velocity_bc.parse_parameters(handler);
    prm.parse(handler);
    handler.enter_subsection("Active nematic");
    stokes_parameters.parse_parameters(handler);
    field_output.parse_parameters(handler, active_nematic_fields);
    handler.leave_subsection();
    if (!velocity_bc.traction.empty())
      throw InputError("Boundary conditions/Traction",
                       "the active nematic takes the Ericksen stress as a body force, which is exact only "
                       "without traction boundaries; use no-slip, free-slip, prescribed or periodic boundaries");
    if (!prm.physics.viscoelastic() && field_output.enabled() && field_output.wants("polymer stress"))
      throw InputError("Active nematic/Output/Fields", "'polymer stress' needs 'Physics/Polymer viscosity' > 0");
    if (!prm.physics.flow)
      {
        for (const std::string field : {"velocity", "pressure", "vorticity"})
          if (field_output.enabled() && field_output.wants(field))
            throw InputError("Active nematic/Output/Fields", "'" + field + "' needs the flow (Physics/Flow = true)");
        if (!velocity_bc.no_slip.empty() || !velocity_bc.free_slip.empty() || !velocity_bc.prescribed.empty())
          throw InputError("Boundary conditions", "velocity boundary conditions need the flow (Active nematic/Physics/"
                                                  "Flow = true); remove them for a run without flow");
      }
    if (dim == 3 && field_output.wants("defects"))
      throw InputError("Active nematic/Output/Fields", "'defects' is available in 2D only");
    stabilisation = prm.time.bulk_stabilisation >= 0 ? prm.time.bulk_stabilisation : prm.physics.bulk.stiffness();
    // Backflow adds the relaxation (xi - S)^2/(2 eta) L k^2 to the director
    // mode of wave number k (the Gamma L k^2 of the elasticity's), explicitly;
    // bounding it by an implicit multiple of B keeps SBDF2 stable at any dt.
    const double S_max =
      std::max({prm.physics.bulk.template equilibrium_order<dim>(), prm.initial.order, prm.order_bc.order});
    // The bulk energy's C (tr Q^2)^2 holds |Q| near S_eq; a hundred times more is a runaway.
    order_runaway = 100 * std::max(1.0, S_max);
    backflow_stabilisation = prm.time.backflow_stabilisation >= 0 ? prm.time.backflow_stabilisation
                             : !prm.physics.flow                   ? 0.
                                                                   : std::pow(std::abs(prm.physics.xi) + S_max, 2) / (2 * prm.physics.eta * prm.physics.Gamma);

    // What a restart may change: the end, the step budget, output,
    // postprocessors and the checkpoint settings; nothing that alters the state.
    prm.fingerprint = parameter_fingerprint(
      handler, {"Model", "Dimension", "Mesh/", "Boundary conditions/", "Active nematic/"},
      {"Active nematic/Time stepping/End time", "Active nematic/Time stepping/Maximum steps", "Active nematic/Output/",
       "Active nematic/Postprocessors/", "Active nematic/Checkpoint/"});
    resume_from = checkpoint::resume_point(handler.get("Output directory"), prm.checkpoint.resume, prm.fingerprint,
                                           "Active nematic/Checkpoint/Resume", active_nematic_restart_may_change);
  }


  template <int dim>
  std::array<double, 2>
  ActiveNematicModel<dim>::periods() const
  {
    // The periods of the periodic directions (0 otherwise), from the mesh's bounding box.
    std::array<double, 2> period{{0, 0}};
    for (const PeriodicPair &pair : mesh.periodic_pairs())
      if (pair.direction < 2)
        {
          double lo = std::numeric_limits<double>::max(), hi = -lo;
          for (const auto &cell : triangulation->active_cell_iterators())
            if (cell->is_locally_owned())
              for (const unsigned int v : cell->vertex_indices())
                {
                  lo = std::min(lo, cell->vertex(v)[pair.direction]);
                  hi = std::max(hi, cell->vertex(v)[pair.direction]);
                }
          period[pair.direction] =
            Utilities::MPI::max(hi, communicator) - Utilities::MPI::min(lo, communicator);
        }
    return period;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::setup_space()
  {
    distribute_dofs_in_mesh_order(*dof_handler, *fe);
    owned_dofs    = dof_handler->locally_owned_dofs();
    relevant_dofs = DoFTools::extract_locally_relevant_dofs(*dof_handler);

    std::set<types::boundary_id> anchored;
    for (const auto &[id, kind] : prm.order_bc.strong)
      anchored.insert(id);
    make_field_constraints(*dof_handler, mesh.periodic_pairs(), anchored, field_constraints, increment_constraints);

    order_ghosted.reinit(owned_dofs, relevant_dofs, communicator);
    molecular_field.reinit(owned_dofs, relevant_dofs, communicator);
    anchoring_load.reinit(owned_dofs, communicator);
    assemble_constant_matrices();
  }


  template <int dim>
  Tensor<2, dim>
  ActiveNematicModel<dim>::anchored_tensor(const Anchoring kind, const Point<dim> &x, const Tensor<1, dim> &normal) const
  {
    Tensor<1, dim> n;
    switch (kind)
      {
        case Anchoring::initial:
          return prm.initial.value(x);
        case Anchoring::normal:
          n = normal;
          break;
        case Anchoring::tangent:
          n[0] = -normal[1];
          n[1] = normal[0];
          break;
        case Anchoring::angle:
          {
            const double a = prm.order_bc.angle->value(x);
            n[0]           = std::cos(a);
            n[1]           = std::sin(a);
            break;
          }
        case Anchoring::vector:
          for (unsigned int d = 0; d < dim; ++d)
            n[d] = prm.order_bc.vector->value(x, d);
          break;
      }
    const double norm = n.norm();
    return norm > 0 ? nematic::uniaxial<dim>(prm.order_bc.order, n / norm) : Tensor<2, dim>();
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::apply_strong_anchoring(Vector &q) const
  {
    // Q0 at the support points of the anchored boundary DoFs (the normal of
    // the face they are found on).
    if (prm.order_bc.strong.empty())
      return;
    const Quadrature<dim - 1> support(fe->base_element(0).get_unit_face_support_points());
    FEFaceValues<dim>         face_values(*mapping, *fe, support, update_quadrature_points | update_normal_vectors);
    std::vector<types::global_dof_index> face_dofs(fe->n_dofs_per_face());
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->at_boundary(f))
            if (const auto it = prm.order_bc.strong.find(cell->face(f)->boundary_id()); it != prm.order_bc.strong.end())
              {
                face_values.reinit(cell, f);
                cell->face(f)->get_dof_indices(face_dofs);
                for (unsigned int i = 0; i < face_dofs.size(); ++i)
                  {
                    const auto [component, point] = fe->face_system_to_component_index(i);
                    if (!owned_dofs.is_element(face_dofs[i]))
                      continue;
                    const Tensor<2, dim> Q0 =
                      anchored_tensor(it->second, face_values.quadrature_point(point), face_values.normal_vector(point));
                    q[face_dofs[i]] = scalar_product(Q0, nematic::basis<dim>()[component]);
                  }
              }
    q.compress(VectorOperation::insert);
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::local_matrices(const typename DoFHandler<dim>::active_cell_iterator &cell,
                                          FEValues<dim> &values, FEFaceValues<dim> &face_values,
                                          FullMatrix<double> &cell_mass, FullMatrix<double> &cell_elastic,
                                          dealii::Vector<double> &cell_anchoring) const
  {
    // The cell's mass matrix, elastic operator (L1 |grad q|^2 + L2 |div Q|^2,
    // plus W |q|^2 on weakly anchored faces) and anchoring load W Q0 : Phi.
    const unsigned int n  = fe->n_dofs_per_cell();
    const double       L1 = prm.physics.L1, L2 = prm.physics.L2, W = prm.order_bc.weak_strength;
    values.reinit(cell);
    cell_mass      = 0;
    cell_elastic   = 0;
    cell_anchoring = 0;
    for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int   a      = fe->system_to_component_index(i).first;
          const Tensor<1, dim> grad_i = values.shape_grad(i, q);
          // div Phi_i = E_a grad phi_i
          const Tensor<1, dim> div_i = nematic::basis<dim>()[a] * grad_i;
          for (unsigned int j = 0; j < n; ++j)
            {
              const unsigned int   b      = fe->system_to_component_index(j).first;
              const Tensor<1, dim> grad_j = values.shape_grad(j, q);
              if (a == b)
                {
                  cell_mass(i, j) += values.shape_value(i, q) * values.shape_value(j, q) * values.JxW(q);
                  cell_elastic(i, j) += L1 * (grad_i * grad_j) * values.JxW(q);
                }
              if (L2 != 0)
                cell_elastic(i, j) += L2 * (div_i * (nematic::basis<dim>()[b] * grad_j)) * values.JxW(q);
            }
        }
    for (const unsigned int f : cell->face_indices())
      if (cell->at_boundary(f))
        if (const auto it = prm.order_bc.weak.find(cell->face(f)->boundary_id()); it != prm.order_bc.weak.end())
          {
            face_values.reinit(cell, f);
            for (unsigned int q = 0; q < face_values.n_quadrature_points; ++q)
              {
                const Tensor<2, dim> Q0 =
                  anchored_tensor(it->second, face_values.quadrature_point(q), face_values.normal_vector(q));
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int a = fe->system_to_component_index(i).first;
                    cell_anchoring(i) += W * scalar_product(Q0, nematic::basis<dim>()[a]) *
                                         face_values.shape_value(i, q) * face_values.JxW(q);
                    for (unsigned int j = 0; j < n; ++j)
                      if (a == fe->system_to_component_index(j).first)
                        cell_elastic(i, j) +=
                          W * face_values.shape_value(i, q) * face_values.shape_value(j, q) * face_values.JxW(q);
                  }
              }
          }
  }


  template <int dim>
  template <typename Add>
  void
  ActiveNematicModel<dim>::for_each_cell_matrix(const Add &add) const
  {
    const QGauss<dim>  quadrature = cell_quadrature();
    FEValues<dim>      values(*mapping, *fe, quadrature, update_values | update_gradients | update_JxW_values);
    FEFaceValues<dim>  face_values(*mapping, *fe, QGauss<dim - 1>(prm.velocity_degree + 1),
                                   update_values | update_JxW_values | update_quadrature_points | update_normal_vectors);
    const unsigned int n = fe->n_dofs_per_cell();
    FullMatrix<double> cell_mass(n, n), cell_elastic(n, n);
    dealii::Vector<double>               cell_anchoring(n);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          local_matrices(cell, values, face_values, cell_mass, cell_elastic, cell_anchoring);
          cell->get_dof_indices(dofs);
          add(dofs, cell_mass, cell_elastic, cell_anchoring);
        }
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::assemble_constant_matrices()
  {
    // The mass matrix M and the elastic operator B with the field
    // constraints, and the anchoring load.
    reinit_field_matrix(mass, *dof_handler, field_constraints, communicator);
    reinit_field_matrix(elastic_operator, *dof_handler, field_constraints, communicator);
    reinit_field_matrix(implicit_matrix, *dof_handler, increment_constraints, communicator);
    for_each_cell_matrix([&](const std::vector<types::global_dof_index> &dofs, const FullMatrix<double> &cell_mass,
                             const FullMatrix<double> &cell_elastic, const dealii::Vector<double> &cell_anchoring) {
      field_constraints.distribute_local_to_global(cell_mass, dofs, mass);
      field_constraints.distribute_local_to_global(cell_elastic, cell_anchoring, dofs, elastic_operator, anchoring_load);
    });
    mass.compress(VectorOperation::add);
    elastic_operator.compress(VectorOperation::add);
    anchoring_load.compress(VectorOperation::add);
    mass_preconditioner = std::make_unique<TrilinosWrappers::PreconditionJacobi>();
    mass_preconditioner->initialize(mass);
    implicit_factor = -1;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::build_implicit_matrix(const double factor)
  {
    // K = (factor + s) M + (1 + s_b) B with the increment constraints (the
    // SBDF2 matrix divided by dt Gamma), and its AMG.
    if (factor == implicit_factor)
      return;
    implicit_matrix       = 0;
    const unsigned int n  = fe->n_dofs_per_cell();
    FullMatrix<double> cell_matrix(n, n);
    for_each_cell_matrix([&](const std::vector<types::global_dof_index> &dofs, const FullMatrix<double> &cell_mass,
                             const FullMatrix<double> &cell_elastic, const dealii::Vector<double> &) {
      cell_matrix.equ(factor + stabilisation, cell_mass, 1 + backflow_stabilisation, cell_elastic);
      increment_constraints.distribute_local_to_global(cell_matrix, dofs, implicit_matrix);
    });
    implicit_matrix.compress(VectorOperation::add);
    implicit_preconditioner = std::make_unique<TrilinosWrappers::PreconditionAMG>();
    TrilinosWrappers::PreconditionAMG::AdditionalData amg;
    amg.elliptic              = true;
    amg.higher_order_elements = fe->degree > 1;
    implicit_preconditioner->initialize(implicit_matrix, amg);
    implicit_factor = factor;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::compute_molecular_field(const Vector &q)
  {
    // (H, phi) = -(B q)(phi) - (f'(Q), Phi) + W oint_weak Q0 : Phi
    //            + oint_anchored (L1 d_n Q + L2 (div Q) (x) n) : Phi,
    // the last term the boundary flux, so that H at anchored nodes is the
    // strong-form molecular field rather than a reaction.
    order_ghosted = q;
    Vector load(owned_dofs, communicator), Bq(owned_dofs, communicator);
    elastic_operator.vmult(Bq, q);
    const QGauss<dim>     quadrature = cell_quadrature();
    const QGauss<dim - 1> face_quadrature(prm.velocity_degree + 1);
    FEValues<dim>         values(*mapping, *fe, quadrature, update_values | update_JxW_values);
    FEFaceValues<dim>     face_values(*mapping, *fe, face_quadrature,
                                      update_values | update_gradients | update_normal_vectors | update_JxW_values);
    const unsigned int    n = fe->n_dofs_per_cell();
    dealii::Vector<double> cell_load(n);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<dealii::Vector<double>>  q_values(quadrature.size(), dealii::Vector<double>(nc));
    std::vector<std::vector<Tensor<1, dim>>> face_gradients(face_quadrature.size(), std::vector<Tensor<1, dim>>(nc));
    std::vector<unsigned int>                component(n);
    for (unsigned int i = 0; i < n; ++i)
      component[i] = fe->system_to_component_index(i).first;
    for (const auto &cell : dof_handler->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(order_ghosted, q_values);
          cell_load = 0;
          for (unsigned int k = 0; k < quadrature.size(); ++k)
            {
              const Tensor<2, dim> Q     = nematic::tensor<dim>(q_values[k]);
              const Tensor<2, dim> dfdQ  = prm.physics.bulk.derivative(Q);
              for (unsigned int i = 0; i < n; ++i)
                cell_load(i) -= scalar_product(dfdQ, nematic::basis<dim>()[component[i]]) * values.shape_value(i, k) *
                                values.JxW(k);
            }
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) && prm.order_bc.strong.count(cell->face(f)->boundary_id()))
              {
                face_values.reinit(cell, f);
                face_values.get_function_gradients(order_ghosted, face_gradients);
                for (unsigned int k = 0; k < face_quadrature.size(); ++k)
                  {
                    const Tensor<1, dim> &normal = face_values.normal_vector(k);
                    std::array<Tensor<1, dim>, nc> g;
                    for (unsigned int a = 0; a < nc; ++a)
                      g[a] = face_gradients[k][a];
                    const Tensor<1, dim> div = internal::NematicFields<dim>::divergence_of(g);
                    for (unsigned int i = 0; i < n; ++i)
                      {
                        const unsigned int a    = component[i];
                        double             flux = prm.physics.L1 * (g[a] * normal);
                        if (prm.physics.L2 != 0)
                          flux += prm.physics.L2 * (div * (nematic::basis<dim>()[a] * normal));
                        cell_load(i) += flux * face_values.shape_value(i, k) * face_values.JxW(k);
                      }
                  }
              }
          cell->get_dof_indices(dofs);
          field_constraints.distribute_local_to_global(cell_load, dofs, load);
        }
    load.compress(VectorOperation::add);
    load -= Bq;
    load += anchoring_load;
    // Constrained rows of B q are not part of the residual.
    field_constraints.set_zero(load);
    Vector        h(owned_dofs, communicator);
    SolverControl control(1000, 1e-13 * load.l2_norm() + 1e-300);
    SolverCG<Vector> cg(control);
    cg.solve(mass, h, load, *mass_preconditioner);
    field_constraints.distribute(h);
    molecular_field = h;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::solve_flow(Diagnostics &diagnostics)
  {
    const auto       &physics    = prm.physics;
    const QGauss<dim> quadrature = cell_quadrature();
    FEValues<dim>     values(*mapping, *fe, quadrature, update_values | update_gradients);
    std::vector<dealii::Vector<double>>      q_values(quadrature.size(), dealii::Vector<double>(nc)),
      h_values(quadrature.size(), dealii::Vector<double>(nc));
    std::vector<std::vector<Tensor<1, dim>>> q_gradients(quadrature.size(), std::vector<Tensor<1, dim>>(nc));
    std::vector<Tensor<2, dim>>              polymer_stress(quadrature.size());

    const double implicit_polymer_viscosity =
      polymer ? polymer->implicit_viscosity_factor() * physics.polymer_viscosity : 0.;
    // The polymer's implicit viscosity changes with the step's weights (only
    // at the first steps with a fixed dt): the matrix follows it.
    if (implicit_polymer_viscosity != assembled_polymer_viscosity)
      stokes_matrix_assembled = false;
    assembled_polymer_viscosity = implicit_polymer_viscosity;
    typename StokesSolver<dim>::Data data;
    data.cell_extra_stress = true;
    data.cell_coefficients = [&](const typename Triangulation<dim>::active_cell_iterator &tria_cell,
                                 std::vector<typename StokesSolver<dim>::Data::PointCoefficients> &coefficients) {
      const typename DoFHandler<dim>::active_cell_iterator cell(&dof_handler->get_triangulation(), tria_cell->level(),
                                                                tria_cell->index(), dof_handler.get());
      values.reinit(cell);
      values.get_function_values(order_ghosted, q_values);
      values.get_function_values(molecular_field, h_values);
      values.get_function_gradients(order_ghosted, q_gradients);
      if (polymer)
        polymer->explicit_stress(tria_cell, polymer_stress);
      for (unsigned int k = 0; k < quadrature.size(); ++k)
        {
          auto                &c = coefficients[k];
          const Tensor<2, dim> Q = nematic::tensor<dim>(q_values[k]);
          const Tensor<2, dim> H = nematic::tensor<dim>(h_values[k]);
          c.viscosity            = physics.eta + implicit_polymer_viscosity;
          c.extra_stress         = nematic::reversible_stress(H, Q, physics.xi);
          if (polymer)
            c.extra_stress += polymer_stress[k];
          if (physics.active())
            c.extra_stress -= physics.zeta * Q;
          // Ericksen: -(grad Q)^T : H = -sum_a H_a grad q_a
          c.body_force = Tensor<1, dim>();
          for (unsigned int a = 0; a < nc; ++a)
            c.body_force -= h_values[k][a] * q_gradients[k][a];
        }
    };
    stokes->assemble(data, !stokes_matrix_assembled);
    stokes_matrix_assembled       = true;
    diagnostics.stokes_iterations = stokes->solve().outer_iterations;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::assemble_explicit_load(Evaluation &e)
  {
    // e_i = int [-(v.grad)Q + S(grad v, Q) + Gamma (-f'(Q) + s Q)] : Phi_i
    //       + Gamma W oint_weak Q0 : Phi_i, and the diagnostics.
    const auto       &physics    = prm.physics;
    const QGauss<dim> quadrature = cell_quadrature();
    FEValues<dim>     values(*mapping, *fe, quadrature,
                             update_values | update_gradients | update_JxW_values | update_quadrature_points);
    std::optional<FEValues<dim>> flow_values;
    if (stokes)
      flow_values.emplace(*mapping, stokes->get_fe(), quadrature, update_values | update_gradients);
    FEFaceValues<dim> face_values(*mapping, *fe, QGauss<dim - 1>(prm.velocity_degree + 1),
                                  update_values | update_JxW_values | update_quadrature_points | update_normal_vectors);
    const FEValuesExtractors::Vector velocity(0);
    const unsigned int               n = fe->n_dofs_per_cell();
    dealii::Vector<double>           cell_load(n);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<dealii::Vector<double>>  q_values(quadrature.size(), dealii::Vector<double>(nc)),
      h_values(quadrature.size(), dealii::Vector<double>(nc));
    std::vector<std::vector<Tensor<1, dim>>> q_gradients(quadrature.size(), std::vector<Tensor<1, dim>>(nc));
    std::vector<Tensor<1, dim>> v_values(quadrature.size());
    std::vector<Tensor<2, dim>> v_gradients(quadrature.size());
    std::vector<unsigned int>   component(n);
    for (unsigned int i = 0; i < n; ++i)
      component[i] = fe->system_to_component_index(i).first;
    e.explicit_load.reinit(owned_dofs, communicator);
    Diagnostics &d = e.diagnostics;
    double       volume = 0, order_integral = 0;
    d.free_energy = d.kinetic_energy = d.max_velocity = 0;
    d.relaxational_dissipation = d.viscous_dissipation = d.solvent_dissipation = d.active_power = d.coupling_power = 0;
    d.mean_solvent_shear_stress = d.mean_shear_rate = 0;
    for (const auto &cell : dof_handler->active_cell_iterators())
      {
        if (cell->is_locally_owned())
          {
            values.reinit(cell);
            values.get_function_values(order_ghosted, q_values);
            values.get_function_values(molecular_field, h_values);
            values.get_function_gradients(order_ghosted, q_gradients);
            if (stokes)
              {
                const typename DoFHandler<dim>::active_cell_iterator flow_cell(
                  &stokes->get_dof_handler().get_triangulation(), cell->level(), cell->index(), &stokes->get_dof_handler());
                flow_values->reinit(flow_cell);
                (*flow_values)[velocity].get_function_values(stokes->solution(), v_values);
                (*flow_values)[velocity].get_function_gradients(stokes->solution(), v_gradients);
              }
            cell_load = 0;
            for (unsigned int k = 0; k < quadrature.size(); ++k)
              {
                const double         JxW = values.JxW(k);
                const Tensor<2, dim> Q   = nematic::tensor<dim>(q_values[k]);
                const Tensor<2, dim> H   = nematic::tensor<dim>(h_values[k]);
                const Tensor<2, dim> &W  = v_gradients[k];
                const Tensor<2, dim> corotation = nematic::corotation(W, Q, physics.xi);
                const Tensor<2, dim> bulk       = physics.bulk.derivative(Q);
                for (unsigned int a = 0; a < nc; ++a)
                  d.coupling_power += h_values[k][a] *
                                      (-(v_values[k] * q_gradients[k][a]) +
                                       scalar_product(corotation, nematic::basis<dim>()[a])) * JxW;
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int a    = component[i];
                    const double       rate = -(v_values[k] * q_gradients[k][a]) +
                                        scalar_product(corotation, nematic::basis<dim>()[a]) +
                                        physics.Gamma * (-scalar_product(bulk, nematic::basis<dim>()[a]) +
                                                         stabilisation * q_values[k][a]);
                    cell_load(i) += rate * values.shape_value(i, k) * JxW;
                  }
                // Diagnostics.
                double elastic = 0;
                std::array<Tensor<1, dim>, nc> g;
                for (unsigned int a = 0; a < nc; ++a)
                  {
                    g[a] = q_gradients[k][a];
                    elastic += 0.5 * physics.L1 * (g[a] * g[a]);
                  }
                if (physics.L2 != 0)
                  elastic += 0.5 * physics.L2 * internal::NematicFields<dim>::divergence_of(g).norm_square();
                const Tensor<2, dim> D = 0.5 * (W + transpose(W));
                d.free_energy += (physics.bulk.energy_density(Q) + elastic) * JxW;
                d.kinetic_energy += 0.5 * (v_values[k] * v_values[k]) * JxW;
                d.max_velocity = std::max(d.max_velocity, v_values[k].norm());
                d.relaxational_dissipation += physics.Gamma * scalar_product(H, H) * JxW;
                d.viscous_dissipation += 2 * (physics.eta + assembled_polymer_viscosity) * scalar_product(D, D) * JxW;
                d.solvent_dissipation += 2 * physics.eta * scalar_product(D, D) * JxW;
                d.mean_solvent_shear_stress += 2 * physics.eta * D[0][1] * JxW;
                d.mean_shear_rate += 2 * D[0][1] * JxW;
                if (physics.active())
                  d.active_power += physics.zeta * scalar_product(Q, W) * JxW;
                order_integral += nematic::scalar_order<dim>(scalar_product(Q, Q)) * JxW;
                volume += JxW;
              }
            // The weak anchoring's surface energy.
            for (const unsigned int f : cell->face_indices())
              if (cell->at_boundary(f))
                if (const auto it = prm.order_bc.weak.find(cell->face(f)->boundary_id()); it != prm.order_bc.weak.end())
                  {
                    face_values.reinit(cell, f);
                    std::vector<dealii::Vector<double>> face_q(face_values.n_quadrature_points,
                                                               dealii::Vector<double>(nc));
                    face_values.get_function_values(order_ghosted, face_q);
                    for (unsigned int k = 0; k < face_values.n_quadrature_points; ++k)
                      {
                        const Tensor<2, dim> difference =
                          nematic::tensor<dim>(face_q[k]) -
                          anchored_tensor(it->second, face_values.quadrature_point(k), face_values.normal_vector(k));
                        d.free_energy +=
                          0.5 * prm.order_bc.weak_strength * scalar_product(difference, difference) * face_values.JxW(k);
                      }
                  }
            cell->get_dof_indices(dofs);
            field_constraints.distribute_local_to_global(cell_load, dofs, e.explicit_load);
          }
      }
    e.explicit_load.compress(VectorOperation::add);
    e.explicit_load.add(physics.Gamma, anchoring_load);
    field_constraints.set_zero(e.explicit_load);
    const double sums[11] = {d.free_energy,    d.kinetic_energy, d.relaxational_dissipation,    d.viscous_dissipation,
                             d.active_power,   order_integral,   volume,                        d.coupling_power,
                             d.mean_shear_rate, d.mean_solvent_shear_stress, d.solvent_dissipation};
    double       total[11];
    Utilities::MPI::sum(ArrayView<const double>(sums, 11), communicator, ArrayView<double>(total, 11));
    d.solvent_dissipation       = total[10];
    d.coupling_power            = total[7];
    d.mean_shear_rate           = total[8] / total[6];
    d.mean_solvent_shear_stress = total[9] / total[6];
    d.free_energy              = total[0];
    d.kinetic_energy           = total[1];
    d.relaxational_dissipation = total[2];
    d.viscous_dissipation      = total[3];
    d.active_power             = total[4];
    d.mean_order               = total[5] / total[6];
    d.max_velocity             = Utilities::MPI::max(d.max_velocity, communicator);
    d.wall_friction_dissipation = stokes ? stokes->wall_friction_dissipation() : 0.;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::evaluate(const Vector &q, Evaluation &e, const double time, const BlockVector *saved_flow,
                                    const bool previous)
  {
    compute_molecular_field(q);
    if (stokes)
      {
        if (saved_flow)
          stokes->set_solution(*saved_flow);
        else
          {
            if (!velocity_bc.prescribed.empty())
              stokes->set_boundary_time(time);
            solve_flow(e.diagnostics);
            if (polymer)
              polymer->complete_step(stokes->get_dof_handler(), stokes->solution());
          }
        if (polymer)
          {
            e.flow            = stokes->solution();
            e.polymer_moments =
              polymer->assemble_load(stokes->get_dof_handler(), stokes->solution(), e.polymer_load, previous);
          }
      }
    assemble_explicit_load(e);
    if (backflow_stabilisation > 0)
      {
        Vector Bq(owned_dofs, communicator);
        elastic_operator.vmult(Bq, q);
        e.explicit_load.add(prm.physics.Gamma * backflow_stabilisation, Bq);
        field_constraints.set_zero(e.explicit_load);
      }
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::adapt_mesh(const std::vector<Vector *> &states, const double time,
                                      std::vector<BlockVector> *gel_flows)
  {
    std::vector<Vector> ghosted(states.size(), Vector(owned_dofs, relevant_dofs, communicator));
    for (unsigned int k = 0; k < states.size(); ++k)
      ghosted[k] = *states[k];
    const auto           &refinement = prm.refinement;
    dealii::Vector<float> indicators(triangulation->n_active_cells());
    KellyErrorEstimator<dim>::estimate(*mapping, *dof_handler, QGauss<dim - 1>(prm.order_degree + 1), {}, ghosted[0],
                                       indicators);
    parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
      *triangulation, indicators, refinement.refine_fraction, refinement.coarsen_fraction);
    if (refinement.at_defects) // defect cores (3D: lines) and their face neighbours: refined, never coarsened
      refine_marked_cells_and_neighbours(*triangulation, defect_core_cells(ghosted[0]));
    clamp_refinement_flags(*triangulation, refinement.minimum_level, refinement.maximum_level);
    parallel::distributed::SolutionTransfer<dim, Vector> transfer(*dof_handler);
    std::vector<const Vector *>                          old_states;
    for (const Vector &v : ghosted)
      old_states.push_back(&v);
    triangulation->prepare_coarsening_and_refinement();
    transfer.prepare_for_coarsening_and_refinement(old_states);
    std::optional<parallel::distributed::SolutionTransfer<dim, BlockVector>> flow_transfer;
    std::vector<BlockVector>                                                 old_flows;
    if (gel_flows)
      {
        polymer->prepare_for_refinement();
        for (const BlockVector &v : *gel_flows)
          {
            old_flows.emplace_back(stokes->owned_partitioning(), stokes->relevant_partitioning(), communicator);
            old_flows.back() = v;
          }
        std::vector<const BlockVector *> sources;
        for (const BlockVector &v : old_flows)
          sources.push_back(&v);
        flow_transfer.emplace(stokes->get_dof_handler());
        flow_transfer->prepare_for_coarsening_and_refinement(sources);
      }
    triangulation->execute_coarsening_and_refinement();
    if (stokes)
      {
        stokes->setup_dofs(time);
        stokes_matrix_assembled = false;
      }
    if (gel_flows)
      {
        polymer->interpolate_after_refinement();
        std::vector<BlockVector *> targets;
        for (BlockVector &v : *gel_flows)
          {
            v.reinit(stokes->owned_partitioning(), communicator);
            targets.push_back(&v);
          }
        flow_transfer->interpolate(targets);
      }
    setup_space();
    for (Vector *v : states)
      v->reinit(owned_dofs, communicator);
    std::vector<Vector *> targets(states);
    transfer.interpolate(targets);
    for (Vector *v : states)
      {
        apply_strong_anchoring(*v);
        field_constraints.distribute(*v);
      }
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::write_output(const double t, RunContext &context)
  {
    if (!field_output.enabled())
      return;
    DataOut<dim> data_out;
    data_out.attach_triangulation(*triangulation);
    std::vector<std::string> q_names;
    for (unsigned int a = 0; a < nc; ++a)
      q_names.push_back("Q_" + std::to_string(a + 1));
    if (field_output.wants("Q"))
      data_out.add_data_vector(*dof_handler, order_ghosted, q_names);
    if (field_output.wants("molecular field"))
      {
        std::vector<std::string> h_names;
        for (unsigned int a = 0; a < nc; ++a)
          h_names.push_back("H_" + std::to_string(a + 1));
        data_out.add_data_vector(*dof_handler, molecular_field, h_names);
      }
    internal::NematicFields<dim> derived(prm.physics, field_output.wants("order"), field_output.wants("director"),
                                         field_output.wants("free energy"));
    if (field_output.wants("order") || field_output.wants("director") || field_output.wants("free energy"))
      data_out.add_data_vector(*dof_handler, order_ghosted, derived);
    std::vector<std::string> flow_names(dim, field_output.wants("velocity") ? "velocity" : "unused_velocity");
    flow_names.emplace_back(field_output.wants("pressure") ? "pressure" : "unused_pressure");
    std::vector<DataComponentInterpretation::DataComponentInterpretation> flow_kind(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    flow_kind.push_back(DataComponentInterpretation::component_is_scalar);
    if (field_output.wants("velocity") || field_output.wants("pressure"))
      data_out.add_data_vector(stokes->get_dof_handler(), stokes->solution(), flow_names, flow_kind);
    if (polymer && field_output.wants("polymer stress"))
      polymer->add_to_output(data_out);
    Vorticity<dim> vorticity;
    if (field_output.wants("vorticity")) // (flow fields are refused at parse time without flow)
      data_out.add_data_vector(stokes->get_dof_handler(), stokes->solution(), vorticity);
    data_out.build_patches(*mapping, field_output.patch_subdivisions(prm.velocity_degree),
                           DataOut<dim>::curved_inner_cells);
    if constexpr (dim == 2)
      if (field_output.wants("defects"))
        {
          const auto defects = find_nematic_defects(*dof_handler, order_ghosted, communicator);
          std::ostringstream name;
          name << "defects/defects-" << std::setw(5) << std::setfill('0') << field_output.frame_number() << ".txt";
          const std::filesystem::path file = context.output_path(name.str());
          if (context.is_root())
            {
              std::filesystem::create_directories(file.parent_path());
              write_file_atomically(file, [&](std::ostream &out) {
                out << "# t = " << std::setprecision(17) << t << "\n# x y charge\n";
                for (const auto &d : defects)
                  out << d.x << ' ' << d.y << ' ' << d.charge << '\n';
              });
            }
        }
    field_output.write(data_out, t, context);
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::report_startup(std::ostream &log) const
  {
    const auto  &physics = prm.physics;
    const double S_eq    = physics.bulk.template equilibrium_order<dim>();
    log << "  active nematic (Beris-Edwards Q-tensor), " << dim << "D: mesh " << mesh.description() << ", "
        << triangulation->n_global_active_cells() << " cells; Q Q" << prm.order_degree << " x " << nc << " ("
        << dof_handler->n_dofs() << " DoFs), ";
    if (stokes)
      log << "v/Pi Q" << prm.velocity_degree << "/Q" << prm.velocity_degree - 1 << " (" << stokes->n_dofs()
          << " DoFs)\n  terms: viscous (eta " << physics.eta << "), ";
    else
      log << "no flow (v = 0: relaxational dynamics)\n  terms: ";
    log << "Landau-de Gennes (A "
        << physics.bulk.A << (dim == 3 ? ", B " + std::to_string(physics.bulk.B) : std::string()) << ", C "
        << physics.bulk.C << "; S_eq " << S_eq << "), elasticity L1 " << physics.L1;
    if (physics.L2 != 0)
      log << " and L2 " << physics.L2;
    log << ", mobility Gamma " << physics.Gamma;
    if (stokes)
      {
        log << ", co-rotation";
        if (physics.xi != 0)
          log << " and flow alignment xi " << physics.xi << " (xi/S_eq = " << (S_eq > 0 ? physics.xi / S_eq : 0.)
              << ")";
        log << ", Ericksen stress as the body force -(grad Q)^T : H";
      }
    if (polymer)
      log << ", upper-convected Maxwell stress (eta_p " << physics.polymer_viscosity << ", tau "
          << physics.relaxation_time << "; relaxation and 2 eta_p D implicit with the flow)";
    if (physics.active())
      log << ", activity -zeta Q with zeta " << physics.zeta << (physics.zeta > 0 ? " (extensile)" : " (contractile)");
    else
      log << "; passive";
    log << "\n  order boundaries:";
    if (prm.order_bc.strong.empty() && prm.order_bc.weak.empty())
      log << " none anchored";
    for (const auto &[id, kind] : prm.order_bc.strong)
      log << " " << id << " strong";
    for (const auto &[id, kind] : prm.order_bc.weak)
      log << " " << id << " weak (W " << prm.order_bc.weak_strength << ")";
    log << "; SBDF2 with Gamma (" << 1 + backflow_stabilisation << " B + " << stabilisation << " M) implicit, "
        << (prm.time.fixed_step ? "fixed dt " : "adaptive dt from ") << prm.time.initial_step;
    if (!prm.time.fixed_step)
      log << ", tolerance " << prm.time.tolerance;
    log << ", end time " << prm.time.end_time << std::endl;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::write_line_tables(const std::filesystem::path &directory, const RunState &run)
  {
    write_file_atomically(directory / "disclination_lines.csv", [&](std::ostream &out) { out << run.line_table.str(); });
    write_file_atomically(directory / "disclination_segments.csv",
                          [&](std::ostream &out) { out << run.segment_table.str(); });
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::write_checkpoint(RunContext &context, const RunState &run,
                                            const std::vector<const Vector *> &states,
                                            const std::vector<const BlockVector *> &flows)
  {
    const auto directory = checkpoint::write(context.output_directory(), run.step, communicator,
                                             [&](const std::filesystem::path &directory) {
      // The FE vectors: q^n, q^(n-1), q^(n-2) (zero before they exist), the
      // flows, then the Maxwell stress (read back in this order).
      SerializedVectors<dim, Vector> order_vectors(*dof_handler);
      order_vectors.prepare(states, [&] { return Vector(owned_dofs, relevant_dofs, communicator); });
      std::optional<SerializedVectors<dim, BlockVector>> flow_vectors;
      if (stokes)
        {
          flow_vectors.emplace(stokes->get_dof_handler());
          flow_vectors->prepare(flows, [&] {
            return BlockVector(stokes->owned_partitioning(), stokes->relevant_partitioning(), communicator);
          });
        }
      std::unique_ptr<SerializedVectors<dim, Vector>> polymer_vectors;
      if (polymer)
        polymer_vectors = polymer->prepare_checkpoint();
      triangulation->save((directory / "mesh").string());
      if (!context.is_root())
        return;
      checkpoint::verify_triangulation_data(directory / "mesh", triangulation->n_global_active_cells());
      write_file_atomically(directory / "state.txt", [&](std::ostream &out) {
        out << std::setprecision(17) << run.step << ' ' << run.history << ' ' << run.rejected << ' ' << run.time << ' '
            << run.dt << ' ' << run.dt_1 << ' ' << run.dt_2 << ' ' << run.previous_energy << ' ' << run.previous_rate
            << ' ' << run.next_output << ' ' << run.wall_time << ' ' << run.adapted << ' ' << run.adapt_pending << ' '
            << run.previous_energy_defined << '\n'
            << run.last_defects.size() << '\n';
        for (const NematicDefectPoint &d : run.last_defects)
          out << d.x << ' ' << d.y << ' ' << d.charge << ' ' << d.vx << ' ' << d.vy << '\n';
        out << run.last_lines.size() << '\n';
        for (const DisclinationLine &l : run.last_lines)
          out << l.piercings << ' ' << l.centroid << ' ' << l.radius << ' ' << l.velocity << ' ' << l.radius_rate
              << '\n';
        out << run.last_segments.size() << '\n';
        for (const DisclinationSegment &g : run.last_segments)
          out << g.start << ' ' << g.end << ' ' << g.line << '\n';
      });
      write_file_atomically(directory / "defects.csv", [&](std::ostream &out) { out << run.defect_table.str(); });
      if (dim == 3)
        write_line_tables(directory, run);
      write_file_atomically(directory / "statistics.txt", [&](std::ostream &out) { context.statistics().save(out); });
      write_file_atomically(directory / "output.txt", [&](std::ostream &out) { field_output.save(out); });
      write_fingerprint(directory / "parameters.txt", prm.fingerprint);
    });
    context.log() << "  checkpoint at t = " << run.time << ", step " << run.step << ": " << directory.string()
                  << std::endl;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::read_checkpoint(const std::filesystem::path &directory, RunContext &context, RunState &run,
                                           const std::vector<Vector *> &states, std::vector<BlockVector> &flows)
  {
    std::ifstream in(directory / "state.txt");
    std::size_t   n_defects = 0;
    in >> run.step >> run.history >> run.rejected >> run.time >> run.dt >> run.dt_1 >> run.dt_2 >>
      run.previous_energy >> run.previous_rate >> run.next_output >> run.wall_time >> run.adapted >>
      run.adapt_pending >> run.previous_energy_defined >> n_defects;
    run.last_defects.resize(in ? n_defects : 0);
    for (NematicDefectPoint &d : run.last_defects)
      in >> d.x >> d.y >> d.charge >> d.vx >> d.vy;
    std::size_t n_lines = 0;
    in >> n_lines;
    run.last_lines.resize(in ? n_lines : 0);
    for (DisclinationLine &l : run.last_lines)
      {
        in >> l.piercings >> l.centroid >> l.radius;
        for (unsigned int i = 0; i < 3; ++i)
          in >> l.velocity[i];
        in >> l.radius_rate;
      }
    std::size_t n_segments = 0;
    in >> n_segments;
    run.last_segments.resize(in ? n_segments : 0);
    for (DisclinationSegment &g : run.last_segments)
      in >> g.start >> g.end >> g.line;
    std::ifstream defects(directory / "defects.csv");
    run.defect_table << defects.rdbuf();
    if (dim == 3)
      {
        std::ifstream lines(directory / "disclination_lines.csv"), segments(directory / "disclination_segments.csv");
        run.line_table << lines.rdbuf();
        run.segment_table << segments.rdbuf();
        if (!lines || !segments)
          throw std::runtime_error("the checkpoint " + directory.string() +
                                   " is unreadable (disclination_lines.csv, disclination_segments.csv)");
      }
    if (!in || !defects)
      throw std::runtime_error("the checkpoint " + directory.string() + " is unreadable (state.txt, defects.csv)");

    triangulation->load((directory / "mesh").string());
    checkpoint::verify_triangulation_data(directory / "mesh", triangulation->n_global_active_cells());
    if (stokes)
      stokes->setup_dofs(run.time);
    setup_space();
    for (Vector *v : states)
      v->reinit(owned_dofs, communicator);
    SerializedVectors<dim, Vector>(*dof_handler).load(states);
    if (stokes)
      {
        flows.assign(polymer ? 2 : 1, BlockVector(stokes->owned_partitioning(), communicator));
        std::vector<BlockVector *> targets;
        for (BlockVector &v : flows)
          targets.push_back(&v);
        SerializedVectors<dim, BlockVector>(stokes->get_dof_handler()).load(targets);
      }
    if (polymer)
      polymer->load_checkpoint(communicator);
    std::ifstream statistics(directory / "statistics.txt"), output(directory / "output.txt");
    context.statistics().restore(statistics);
    field_output.restore(output, context);
    context.log() << "  resumed from the checkpoint " << directory.string() << " at t = " << run.time << ", step "
                  << run.step << std::endl;
  }


  template <int dim>
  void
  ActiveNematicModel<dim>::run(RunContext &context)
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
    mapping = std::make_unique<MappingQ<dim>>(mesh.mapping_degree(prm.velocity_degree));
    if (prm.physics.flow)
      stokes = std::make_unique<StokesSolver<dim>>(*triangulation, *mapping, prm.velocity_degree, velocity_bc,
                                                   mesh.periodic_pairs(), stokes_parameters);
    if (prm.physics.viscoelastic())
      polymer = std::make_unique<MaxwellStress<dim>>(*triangulation, *mapping, prm.order_degree,
                                                     prm.velocity_degree + 1, mesh.periodic_pairs(),
                                                     prm.physics.polymer_viscosity, prm.physics.relaxation_time,
                                                     "Active nematic/Physics/Initial polymer stress",
                                                     prm.physics.initial_polymer_stress);
    fe          = std::make_unique<FESystem<dim>>(FE_Q<dim>(prm.order_degree), nc);
    dof_handler = std::make_unique<DoFHandler<dim>>(*triangulation);
    if (stokes && !resume_from)
      stokes->setup_dofs(0);
    if (polymer && !resume_from)
      polymer->setup(communicator);
    if (!resume_from)
      setup_space();

    // The initial Q at the nodes, then the anchored values.
    struct Initial : public Function<dim>
    {
      const InitialOrder<dim> &initial;
      explicit Initial(const InitialOrder<dim> &initial)
        : Function<dim>(nc)
        , initial(initial)
      {}
      void
      vector_value(const Point<dim> &x, dealii::Vector<double> &value) const override
      {
        const auto q = nematic::coordinates<dim>(initial.value(x));
        for (unsigned int a = 0; a < nc; ++a)
          value[a] = q[a];
      }
    } initial(prm.initial);
    prm.initial.period = periods();
    if (prm.initial.period[1] > 0 && prm.initial.period[0] == 0 && !prm.initial.defects.empty())
      throw std::runtime_error("Active nematic/Initial order/Defects: periodic defect fields need x periodic "
                               "whenever y is (the images are summed along x first); make x periodic too, or "
                               "rotate the scene");
    if (prm.initial.period[0] > 0 && prm.initial.period[1] > 0)
      {
        double total = 0;
        for (const NematicDefect &d : prm.initial.defects)
          total += d.charge;
        if (std::abs(total) > 1e-12)
          throw std::runtime_error("Active nematic/Initial order/Defects: the charges add up to " +
                                   std::to_string(total) + "; on a doubly periodic domain they must add up to 0");
      }
    Vector   state, state_1, state_2;
    RunState run;
    // The flows of the checkpoint: v^n (the Stokes solver's initial guess); gels: v^n, v^(n-1).
    std::vector<BlockVector> checkpoint_flows;
    if (resume_from)
      read_checkpoint(*resume_from, context, run, {&state, &state_1, &state_2}, checkpoint_flows);
    else
      {
        for (Vector *v : {&state, &state_1, &state_2})
          v->reinit(owned_dofs, communicator);
        VectorTools::interpolate(*mapping, *dof_handler, initial, state);
        apply_strong_anchoring(state);
        field_constraints.distribute(state);
        run.dt = prm.time.initial_step;
        run.defect_table << (dim == 2 ? "step,time,x,y,charge,vx,vy\n" : "step,time,x,y,z,line\n");
        if (dim == 3)
          {
            run.line_table << "step,time,line,piercings,x,y,z,radius,vx,vy,vz,radius_rate,normal_speed\n";
            run.segment_table << "step,time,line,x,y,z,tx,ty,tz,vx,vy,vz\n";
          }
      }
    report_startup(log);

    Statistics   &stats = context.statistics();
    unsigned int &step = run.step, &history = run.history, &rejected = run.rejected;
    double       &time = run.time, &dt = run.dt, &dt_1 = run.dt_1, &dt_2 = run.dt_2;
    double       &previous_energy = run.previous_energy, &previous_rate = run.previous_rate;
    bool         &previous_energy_defined = run.previous_energy_defined;
    double       &next_output = run.next_output;
    Progress      progress(log, time, prm.time.end_time);
    Timer         wall;
    const double  wall_before = run.wall_time;
    progress.set_step_budget(step, std::max(step, prm.time.maximum_steps));
    Evaluation current, previous, trial; // trial: at the first adaptive step's SBDF1 state, or a gel's new state
    const bool defects_wanted  = prm.count_defects;
    std::vector<NematicDefectPoint> &last_defects = run.last_defects;
    std::ostringstream              &defect_table = run.defect_table;
    defect_table << std::setprecision(12);
    run.line_table << std::setprecision(12);
    run.segment_table << std::setprecision(12);
    const std::array<double, 2> period = periods();
    bool                        stop_now = false; // Stop at defect count reached

    auto record = [&](const double step_dt, const double error) {
      const Diagnostics &d = current.diagnostics;
      stats.add("Step", step);
      stats.add("Time", time);
      stats.add("dt", step_dt);
      if (!prm.time.fixed_step)
        {
          stats.add("Error estimate", error);
          stats.add("Rejected steps", rejected);
        }
      stats.add("Free energy", d.free_energy);
      if (stokes)
        {
          stats.add("Kinetic energy", d.kinetic_energy);
          stats.add("Max velocity", d.max_velocity);
        }
      stats.add("Mean order", d.mean_order);
      stats.add("Relaxational dissipation", d.relaxational_dissipation);
      if (stokes)
        stats.add("Viscous dissipation", d.viscous_dissipation);
      if (stokes && velocity_bc.has_wall_friction())
        stats.add("Wall friction dissipation", d.wall_friction_dissipation);
      if (prm.physics.active())
        stats.add("Active power", d.active_power);
      // A gel stores the Maxwell stress's elastic energy F_p too: the balance is
      // d(F + F_p)/dt = -Gamma|H|^2 - 2 eta|D|^2 + active power - relaxation dissipation
      // (the polymer's power int Sigma : D moves energy between F and F_p).
      const auto  &m            = current.polymer_moments;
      const bool   with_polymer = polymer && m.energy_defined;
      const double energy       = d.free_energy + (with_polymer ? m.elastic_energy : 0.);
      const double rate         = d.energy_rate() - (with_polymer ? m.relaxation_dissipation : 0.);
      const double residual =
        step > 0 ? energy_balance_residual(energy, previous_energy, rate, previous_rate, step_dt,
                                           {d.relaxational_dissipation, d.viscous_dissipation,
                                            d.wall_friction_dissipation, d.active_power,
                                            with_polymer ? m.relaxation_dissipation : 0.})
                 : 0.;
      if (polymer)
        m.add_to(stats);
      add_energy_balance(stats, residual, !polymer || with_polymer, previous_energy_defined);
      if (polymer)
        {
          stats.add("Mean shear rate", d.mean_shear_rate);
          stats.add("Mean shear stress", d.mean_solvent_shear_stress + m.mean_xy);
        }
      // The identity needs the test function v_h to vanish where v is prescribed.
      if (stokes && velocity_bc.prescribed.empty())
        {
          // With a Maxwell stress, the momentum equation adds its stabilised power.
          const double polymer_power = polymer ? current.polymer_moments.explicit_power : 0.;
          const double dissipation = d.viscous_dissipation + d.wall_friction_dissipation;
          const double scale = std::max({dissipation, std::abs(d.active_power), d.relaxational_dissipation,
                                         std::abs(polymer_power), 1e-300});
          stats.add("Power identity residual",
                    std::abs(d.coupling_power - (dissipation - d.active_power + polymer_power)) / scale);
        }
      if (stokes)
        stats.add("Stokes iterations", d.stokes_iterations);
      if constexpr (dim == 2)
        if (defects_wanted)
          {
            auto defects = find_nematic_defects(*dof_handler, order_ghosted, communicator);
            match_defects(defects, last_defects, step_dt, std::numeric_limits<double>::max(), period);
            unsigned int positive = 0;
            for (const auto &x : defects)
              {
                positive += x.charge > 0;
                defect_table << step << ',' << time << ',' << x.x << ',' << x.y << ',' << x.charge << ',' << x.vx
                             << ',' << x.vy << '\n';
              }
            stats.add("Defects", double(defects.size()));
            stats.add("Positive defects", double(positive));
            stats.add("Negative defects", double(defects.size() - positive));
            stats.add("Defect separation", defects.size() == 2 ? periodic_distance(defects[0].x, defects[0].y,
                                                                                    defects[1].x, defects[1].y, period)
                                                                 : 0.);
            last_defects = defects;
            if (step > 0 && prm.stop_at_defects >= 0 && defects.size() == std::size_t(prm.stop_at_defects))
              stop_now = true;
          }
      if constexpr (dim == 3)
        if (defects_wanted)
          {
            Disclinations lines = find_disclinations(*dof_handler, order_ghosted, communicator);
            for (unsigned int k = 0; k < lines.piercings.size(); ++k)
              {
                const Point<3> &x = lines.piercings[k];
                defect_table << step << ',' << time << ',' << x[0] << ',' << x[1] << ',' << x[2] << ','
                             << lines.line_of_piercing[k] << '\n';
              }
            match_disclination_lines(lines.line_summaries, run.last_lines, step_dt);
            match_disclination_segments(lines, run.last_segments, step_dt);
            for (unsigned int k = 0; k < lines.line_summaries.size(); ++k)
              {
                const DisclinationLine &l = lines.line_summaries[k];
                run.line_table << step << ',' << time << ',' << k << ',' << l.piercings;
                for (unsigned int i = 0; i < 3; ++i)
                  run.line_table << ',' << l.centroid[i];
                run.line_table << ',' << l.radius;
                for (unsigned int i = 0; i < 3; ++i)
                  run.line_table << ',' << l.velocity[i];
                run.line_table << ',' << l.radius_rate << ',' << l.normal_speed << '\n';
              }
            for (const DisclinationSegment &g : lines.segments)
              {
                const Point<3>     x       = g.midpoint();
                const Tensor<1, 3> tangent = (g.end - g.start) / std::max((g.end - g.start).norm(), 1e-300);
                run.segment_table << step << ',' << time << ',' << g.line;
                for (const auto &v : {Tensor<1, 3>(x), tangent, g.normal_velocity})
                  for (unsigned int i = 0; i < 3; ++i)
                    run.segment_table << ',' << v[i];
                run.segment_table << '\n';
              }
            run.last_lines    = lines.line_summaries;
            run.last_segments = lines.segments;
            stats.add("Disclination piercings", double(lines.piercings.size()));
            stats.add("Disclination lines", double(lines.line_summaries.size()));
            if (step > 0 && prm.stop_at_defects >= 0 && lines.piercings.size() == std::size_t(prm.stop_at_defects))
              stop_now = true;
          }
      if (prm.refinement.every > 0)
        {
          stats.add("Cells", double(triangulation->n_global_active_cells()));
          if (prm.refinement.at_defects)
            {
              const std::vector<bool> cores = defect_core_cells(order_ghosted);
              int                     level = std::numeric_limits<int>::max();
              for (const auto &cell : triangulation->active_cell_iterators())
                if (cell->is_locally_owned() && cores[cell->active_cell_index()])
                  level = std::min(level, cell->level());
              level = Utilities::MPI::min(level, communicator);
              stats.add("Min level at defects", level == std::numeric_limits<int>::max() ? -1. : double(level));
            }
        }
      stats.add("Wall time", wall_before + wall.wall_time());
      stats.end_row();
      previous_energy = energy;
      previous_rate   = rate;
    };

    Vector rhs, increment, scratch;
    // The work vectors and the evaluations at q^(n-1) and q^n on a new mesh;
    // `flows`: a resumed gel's v^n and v^(n-1), used instead of Stokes solves.
    auto evaluate_on_new_mesh = [&](const std::vector<BlockVector> *flows = nullptr) {
      for (Vector *v : {&rhs, &increment, &scratch})
        v->reinit(owned_dofs, communicator);
      if (history >= 1)
        evaluate(state_1, previous, time - dt_1, flows ? &(*flows)[1] : nullptr, true);
      evaluate(state, current, time, flows ? &(*flows)[0] : nullptr);
    };
    // Mesh adaptation (states q^n and those of the history), the spaces set up
    // again, then the evaluations. A gel's evaluations use its flows moved to the
    // new mesh: a Stokes solve would advance its stress.
    auto adapt = [&]() {
      std::vector<Vector *> states{&state};
      if (history >= 1)
        states.push_back(&state_1);
      if (history >= 2)
        states.push_back(&state_2);
      std::vector<BlockVector> gel_flows;
      if (polymer)
        gel_flows = {current.flow, history >= 1 ? previous.flow : current.flow};
      adapt_mesh(states, time, polymer ? &gel_flows : nullptr);
      for (Vector *v : {&state_1, &state_2})
        if (v->size() != dof_handler->n_dofs())
          v->reinit(owned_dofs, communicator);
      evaluate_on_new_mesh(polymer ? &gel_flows : nullptr);
    };
    const auto  &checkpoints     = prm.checkpoint;
    unsigned int last_checkpoint = resume_from ? step : std::numeric_limits<unsigned int>::max();
    double       last_checkpoint_wall = 0;
    auto         save = [&](const bool adapted, const bool adapt_pending) {
      run.wall_time     = wall_before + wall.wall_time();
      run.adapted       = adapted;
      run.adapt_pending = adapt_pending;
      std::vector<const BlockVector *> flows;
      if (polymer)
        flows = {&current.flow, history >= 1 ? &previous.flow : &current.flow};
      else if (stokes)
        flows = {&stokes->solution()};
      write_checkpoint(context, run, {&state, &state_1, &state_2}, flows);
      last_checkpoint      = step;
      last_checkpoint_wall = wall.wall_time();
    };

    // The tables of the run, once it has ended.
    auto finish = [&]() {
      stats.write_csv(context.output_directory() / "statistics.csv");
      if (defects_wanted && context.is_root())
        write_file_atomically(context.output_directory() / "defects.csv",
                              [&](std::ostream &out) { out << defect_table.str(); });
      if (dim == 3 && defects_wanted && context.is_root())
        write_line_tables(context.output_directory(), run);
      if (!field_output.enabled())
        context.set_main_result("statistics.csv");
    };
    // A run that stopped at 'Stop at defect count' took its checkpoint at the
    // stop: the count of that step, judged by the scene's criterion, ends it again.
    std::size_t last_count = last_defects.size(); // 3D: the piercings
    for (const DisclinationLine &l : run.last_lines)
      last_count += l.piercings;
    if (resume_from && defects_wanted && step > 0 && prm.stop_at_defects >= 0 &&
        last_count == std::size_t(prm.stop_at_defects))
      {
        log << "  the run had already ended: the defect count reached " << prm.stop_at_defects << " at step " << step
            << ", t = " << time << " ('Active nematic/Postprocessors/Stop at defect count'); no further step"
            << std::endl;
        finish();
        return;
      }

    if (!resume_from)
      {
        for (Vector *v : {&rhs, &increment, &scratch})
          v->reinit(owned_dofs, communicator);
        evaluate(state, current, time);
        record(0, 0);
        write_output(time, context);
        next_output = prm.output_interval;
      }
    else if (run.adapt_pending)
      {
        if (polymer) // the flows of the checkpoint's states, which the adaptation moves
          {
            current.flow  = checkpoint_flows[0];
            previous.flow = checkpoint_flows[1];
          }
        adapt(); // as the uninterrupted run did after this step
      }
    else if (polymer)
      evaluate_on_new_mesh(&checkpoint_flows); // the saved flows and stresses: no Stokes solve, bit for bit
    else
      {
        // The evaluations as after a mesh adaptation. The Stokes solves start
        // from zero after an adaptation (setup_dofs): so does the resumed run
        // if the checkpoint's step adapted the mesh (then bit for bit), else
        // from the checkpoint's flow (the solve of q^(n-1) started from that
        // of q^(n-2) in the uninterrupted run: equal to the Stokes tolerance).
        if (!checkpoint_flows.empty() && !run.adapted)
          stokes->set_solution(checkpoint_flows[0]);
        evaluate_on_new_mesh();
      }
    checkpoint_flows.clear();

    const double end = prm.time.end_time;
    while (time < end * (1 - 1e-12) && step < prm.time.maximum_steps)
      {
        dt = std::min({dt, prm.time.maximum_step, end - time});
        // Variable-step SBDF2 (SBDF1 on the first step, L-stable, so that the
        // stiff transient of an initial state is damped rather than mirrored):
        //   alpha q^(n+1) - beta q^n + c q^(n-1) = dt [I(q^(n+1)) + (1 + w) E^n - w E^(n-1)],
        // w = dt/dt_1, alpha = (1 + 2w)/(1 + w), beta = 1 + w, c = w^2/(1 + w), with
        // I(q) = -Gamma K q, K = (1 + s_b) B + s M. The adaptive first step
        // estimates its error against the IMEX trapezoidal rule
        //   q^1 - q^0 = dt [(I(q^1) + I(q^0))/2 + (E^0 + E*)/2], E* at the SBDF1 state.
        const double Gamma = prm.physics.Gamma;
        // Solves (factor M + K) delta = rhs / (dt Gamma) for the increment delta of q^n.
        auto solve_increment = [&](const double factor, Vector &right_hand_side, Vector &q_result) {
          build_implicit_matrix(factor);
          increment_constraints.set_zero(right_hand_side);
          right_hand_side *= 1 / (dt * Gamma);
          increment = 0;
          SolverControl control(1000, 1e-12 * right_hand_side.l2_norm() + 1e-300);
          SolverCG<Vector> cg(control);
          cg.solve(implicit_matrix, increment, right_hand_side, *implicit_preconditioner);
          increment_constraints.distribute(increment);
          q_result = state;
          q_result += increment;
        };
        // K q^n, field-condensed, into `out`.
        auto implicit_operator = [&](Vector &out) {
          elastic_operator.vmult(out, state);
          out *= 1 + backflow_stabilisation;
          mass.vmult(scratch, state);
          out.add(stabilisation, scratch);
        };
        const bool   second = history > 0;
        const double w      = second ? dt / dt_1 : 0;
        const double alpha = second ? (1 + 2 * w) / (1 + w) : 1, beta = second ? 1 + w : 1,
                     c = second ? w * w / (1 + w) : 0;
        // rhs = M (beta q^n - c q^(n-1) - alpha q^n) - dt Gamma K q^n + dt E
        scratch = state;
        scratch *= beta - alpha;
        if (second)
          scratch.add(-c, state_1);
        mass.vmult(rhs, scratch);
        Vector Kq(owned_dofs, communicator);
        implicit_operator(Kq);
        rhs.add(-dt * Gamma, Kq);
        rhs.add(dt * (second ? 1 + w : 1.), current.explicit_load);
        if (second)
          rhs.add(-dt * w, previous.explicit_load);
        Vector q_new(owned_dofs, communicator);
        solve_increment(alpha / (dt * Gamma), rhs, q_new);
        // A gel's stress follows the flow of the new state. With the adaptive
        // step its error joins that of Q, so the new state (its flow and
        // stress) is evaluated, into `trial`, before the step is accepted.
        auto prepare_polymer_step = [&] {
          polymer->prepare_step(alpha, beta, c, w, dt, current.polymer_load,
                                second ? previous.polymer_load : current.polymer_load);
        };
        bool candidate_evaluated = false;
        auto evaluate_candidate  = [&] {
          prepare_polymer_step();
          evaluate(q_new, trial, time + dt);
          candidate_evaluated = true;
        };
        Vector second_order_step; // the first step's trapezoidal rule (its error estimate)
        if (!second && !prm.time.fixed_step)
          {
            if (polymer)
              evaluate_candidate();
            else
              evaluate(q_new, trial, time + dt);
            // rhs = -dt Gamma K q^n + dt (E^0 + E*)/2, matrix M + dt Gamma K / 2
            rhs = Kq;
            rhs *= -dt * Gamma;
            rhs.add(0.5 * dt, current.explicit_load, 0.5 * dt, trial.explicit_load);
            second_order_step.reinit(owned_dofs, communicator);
            solve_increment(2 / (dt * Gamma), rhs, second_order_step);
          }

        double error = 0;
        if (!prm.time.fixed_step)
          {
            // Milne's device against the extrapolation of the accepted states:
            // quadratic once three exist (LTE ~ 2/11 of the difference), else linear (1/2).
            std::vector<double> weights; // of q^n, q^(n-1), q^(n-2)
            double              factor = 0.5;
            if (history >= 2)
              {
                // Lagrange extrapolation through t_n, t_(n-1), t_(n-2) to t_n + dt.
                const double t0 = 0, t1 = -dt_1, t2 = -dt_1 - dt_2, x = dt;
                weights = {(x - t1) * (x - t2) / ((t0 - t1) * (t0 - t2)), (x - t0) * (x - t2) / ((t1 - t0) * (t1 - t2)),
                           (x - t0) * (x - t1) / ((t2 - t0) * (t2 - t1))};
                factor  = 2.0 / 11;
              }
            else if (history == 1)
              weights = {1 + w, -w};
            Vector predicted(state);
            if (history >= 1)
              {
                predicted *= weights[0];
                predicted.add(weights[1], state_1);
                if (history >= 2)
                  predicted.add(weights[2], state_2);
              }
            else
              {
                predicted = second_order_step; // the first step: SBDF1 against the trapezoidal rule
                factor    = 1;
              }
            predicted -= q_new;
            error = factor * predicted.linfty_norm() / prm.time.tolerance;
            // The gel's conformation, by the same device (from the second step on).
            if (polymer && error <= 1)
              {
                if (!candidate_evaluated)
                  evaluate_candidate();
                if (history >= 1)
                  error = std::max(error, factor * polymer->extrapolation_distance(weights) / prm.time.tolerance);
              }
            if (!(error <= 1))
              {
                if (candidate_evaluated)
                  polymer->undo_step();
                ++rejected;
                const double shrink = std::isfinite(error) ? std::max(0.2, 0.9 * std::pow(error, -1.0 / 3)) : 0.25;
                log << "  step " << step + 1 << " at t = " << time << " rejected: dt " << dt << ", error/tolerance "
                    << error << "; retrying with dt " << dt * shrink << std::endl;
                dt *= shrink;
                if (dt < prm.time.minimum_step)
                  throw std::runtime_error("the time step fell below 'Minimum time step' (" +
                                           std::to_string(prm.time.minimum_step) + ") at t = " + std::to_string(time) +
                                           ": Q changes faster than the integrator can follow (activity far above "
                                           "threshold, or unresolved defect cores)");
                continue;
              }
          }
        if (!std::isfinite(q_new.linfty_norm()))
          throw std::runtime_error("non-finite Q at t = " + std::to_string(time + dt) + " with dt " + std::to_string(dt) +
                                   ": use a smaller 'Time step' or the adaptive step (Fixed time step = false)");
        if (q_new.linfty_norm() > order_runaway)
          throw std::runtime_error("Q ran away at t = " + std::to_string(time + dt) + " with dt " + std::to_string(dt) +
                                   ": max |Q_ij| " + std::to_string(q_new.linfty_norm()) + " > 100 max(1, S_eq) (the "
                                   "explicit flow coupling is unstable at this step); use a smaller 'Time step' or "
                                   "the adaptive step (Fixed time step = false)");
        if (polymer && !candidate_evaluated)
          prepare_polymer_step();
        state_2 = state_1;
        state_1 = state;
        state   = q_new;
        dt_2    = dt_1;
        dt_1    = dt;
        time += dt;
        ++step;
        ++history;
        std::swap(previous, current);
        if (candidate_evaluated)
          std::swap(current, trial);
        else
          evaluate(state, current, time);
        if (!std::isfinite(current.diagnostics.free_energy) || !std::isfinite(current.diagnostics.max_velocity))
          throw std::runtime_error("the flow or the free energy became non-finite at t = " + std::to_string(time));
        record(dt, error);
        const bool last = time >= end * (1 - 1e-12) || step == prm.time.maximum_steps || stop_now;
        if (last || prm.output_interval == 0 || time >= next_output * (1 - 1e-12))
          {
            write_output(time, context);
            if (prm.output_interval > 0)
              while (next_output <= time * (1 + 1e-12))
                next_output += prm.output_interval;
          }
        progress.report(step, time, dt, last);
        const bool adaptation_due = prm.refinement.every > 0 && step % prm.refinement.every == 0;
        if (adaptation_due && !last)
          adapt();
        if (!prm.time.fixed_step)
          dt *= std::min(2.0, std::max(0.2, 0.9 * std::pow(std::max(error, 1e-10), -1.0 / 3)));
        // Checkpoints once the step is complete.
        if (checkpoints.due(step, wall.wall_time() - last_checkpoint_wall, communicator))
          save(adaptation_due && !last, adaptation_due && last);
        if (stop_now)
          {
            log << "  the defect count reached " << prm.stop_at_defects << " at t = " << time << std::endl;
            break;
          }
      }
    // A final checkpoint, from which a run with a later end time continues.
    if (checkpoints.enabled() && last_checkpoint != step)
      save(false, prm.refinement.every > 0 && step > 0 && step % prm.refinement.every == 0);
    log << "  " << step << " steps, F " << current.diagnostics.free_energy;
    if (stokes)
      log << ", max |v| " << current.diagnostics.max_velocity;
    log << ", mean S " << current.diagnostics.mean_order << std::endl;
    finish();
  }


} // namespace topofem
