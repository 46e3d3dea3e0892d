#pragma once
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/core/atomic_file.h>
#include <topofem/core/checkpoint.h>
#include <topofem/core/input_error.h>
#include <topofem/core/progress.h>
#include <topofem/core/run_context.h>
#include <topofem/fem/expression.h>
#include <topofem/fem/field_output.h>
#include <topofem/fem/postprocessors.h>
#include <topofem/fem/refinement.h>
#include <topofem/mesh/moving_mesh.h>
#include <topofem/stokes/exact_solution.h>
#include <topofem/stokes/stokes_model.h>
#include <topofem/stokes/stokes_solver.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <iomanip>

namespace topofem
{
  using namespace dealii;

  namespace internal
  {
    inline const std::string stokes_fields = "velocity|pressure|vorticity|partition|error";
  } // namespace internal

  template <int dim>
  class StokesModel : public Model
  {
  public:
    void
    parse_parameters(ParameterHandler &prm) override;
    void
    run(RunContext &context) override;

  private:
    struct Errors
    {
      double velocity_l2 = 0, velocity_h1 = 0, pressure_l2 = 0;
    };

    Errors
    compute_errors(const StokesSolver<dim> &solver) const;

    // q = d d - |d|^2 I / dim of the director expression at x.
    SymmetricTensor<2, dim>
    order_tensor(const Point<dim> &x) const
    {
      Tensor<1, dim> d;
      for (unsigned int c = 0; c < dim; ++c)
        d[c] = director_expression->value(x, c);
      return symmetrize(outer_product(d, d)) - (d * d / dim) * unit_symmetric_tensor<dim>();
    }

    // c (q : eps(u)) q of the exact solution at x.
    SymmetricTensor<2, dim>
    anisotropic_stress(const Point<dim> &x) const
    {
      Tensor<2, dim> grad;
      for (unsigned int c = 0; c < dim; ++c)
        grad[c] = exact->gradient(x, c);
      const SymmetricTensor<2, dim> q = order_tensor(x);
      return anisotropic_expression->value(x) * (q * symmetrize(grad)) * q;
    }
    void
    check_boundary_ids(const Triangulation<dim> &triangulation) const;
    // Flags the cells to refine and coarsen (Strategy, fractions and levels of 'Mesh refinement').
    void
    mark_cells(const StokesSolver<dim> &solver, parallel::distributed::Triangulation<dim> &triangulation) const;
    // Refines and coarsens the mesh; the flow (and a moving mesh's displacement) moves to the new
    // mesh, the flow as the next solve's initial guess. `time`: that of the solver's boundary data.
    void
    refine(StokesSolver<dim> &solver, parallel::distributed::Triangulation<dim> &triangulation,
           MovingMesh<dim> *moving_mesh = nullptr, double time = 0);
    void
    output(const StokesSolver<dim> &solver, double time_or_cycle, RunContext &context);
    // Quasi-static Stokes on a moving mesh (ALE), to "Moving mesh/End time".
    void
    run_moving(RunContext &context, parallel::distributed::Triangulation<dim> &triangulation,
               typename StokesSolver<dim>::Data &data);
    void
    set_time(double t);

    Mesh<dim>                       mesh;
    VelocityBoundaryConditions<dim> boundary_conditions;
    StokesSolverParameters          solver_parameters;
    FieldOutput<dim>                field_output;
    unsigned int                    velocity_degree = 2;
    std::shared_ptr<FunctionParser<dim>> viscosity_expression, body_force_expression;
    std::shared_ptr<FunctionParser<dim>> anisotropic_expression, director_expression; // null: no term
    double                          constant_viscosity = 1; // for exact solutions
    std::unique_ptr<ExactStokesSolution<dim>> exact;
    std::shared_ptr<FunctionParser<dim>>      exact_expression; // "expressions"
    bool exact_boundary_data = true;
    unsigned int cycles = 1;
    unsigned int refine_every = 0; // moving-mesh runs: adapt the mesh every N steps (0: never)
    bool         adaptive = false;
    double       refine_fraction = 0.3, coarsen_fraction = 0.0;
    unsigned int min_level = 0, max_level = 12;
    std::unique_ptr<Mapping<dim>> reference_mapping;
    const Mapping<dim>           *mapping = nullptr; // the current configuration
    MovingMeshParameters          moving_mesh_parameters;
    CheckpointParameters          checkpoint_parameters;
    ParameterFingerprint          fingerprint;  // what a restart must not change
    std::optional<std::filesystem::path> resume_from; // the checkpoint this run continues from
  };

  // An exact solution given as expressions: u (dim) and p.
  template <int dim>
  class ExpressionSolution : public ExactStokesSolution<dim>
  {
  public:
    explicit ExpressionSolution(std::shared_ptr<FunctionParser<dim>> f)
      : f(std::move(f))
    {}
    double
    value(const Point<dim> &x, const unsigned int c) const override
    {
      return f->value(x, c);
    }
    Tensor<1, dim>
    gradient(const Point<dim> &x, const unsigned int c) const override
    {
      return f->gradient(x, c);
    }
    Tensor<1, dim>
    body_force(const Point<dim> &, double) const override
    {
      return Tensor<1, dim>(); // the scene's "Body force" is used instead
    }

  private:
    std::shared_ptr<FunctionParser<dim>> f;
  };

  template <int dim>
  void
  StokesModel<dim>::parse_parameters(ParameterHandler &prm)
  {
    mesh.parse_parameters(prm);
    boundary_conditions.parse_parameters(prm);
    field_output.parse_parameters(prm, internal::stokes_fields);

    prm.enter_subsection("Stokes");
    velocity_degree = prm.get_integer("Velocity degree");
    const std::string viscosity = prm.get("Viscosity");
    viscosity_expression = parse_expression<dim>("Stokes/Viscosity", viscosity, 1);
    body_force_expression =
      parse_expression<dim>("Stokes/Body force", first_components(prm.get("Body force"), dim), dim);
    solver_parameters.parse_parameters(prm);
    moving_mesh_parameters.parse_parameters(prm, "Stokes", dim);
    checkpoint_parameters.parse_parameters(prm);
    if (!moving_mesh_parameters.enabled() &&
        (checkpoint_parameters.enabled() || checkpoint_parameters.resume != CheckpointParameters::Resume::never))
      throw InputError("Stokes/Checkpoint/Every steps",
                       "checkpoints are for moving-mesh runs (Stokes/Moving mesh), the only Stokes runs with a "
                       "time loop; a steady run is repeated instead");
    if (prm.get("Anisotropic viscosity") != "0")
      {
        anisotropic_expression = parse_expression<dim>("Stokes/Anisotropic viscosity",
                                                       prm.get("Anisotropic viscosity"), 1);
        director_expression =
          parse_expression<dim>("Stokes/Director", first_components(prm.get("Director"), dim), dim);
      }

    prm.enter_subsection("Mesh refinement");
    cycles           = prm.get_integer("Cycles");
    adaptive         = prm.get("Strategy") == "adaptive";
    refine_fraction  = prm.get_double("Refine fraction");
    coarsen_fraction = prm.get_double("Coarsen fraction");
    min_level        = prm.get_integer("Minimum level");
    max_level        = prm.get_integer("Maximum level");
    refine_every     = prm.get_integer("Refine every");
    prm.leave_subsection();
    if (refine_every > 0 && !moving_mesh_parameters.enabled())
      throw InputError("Stokes/Mesh refinement/Refine every",
                       "is for moving-mesh runs (Stokes/Moving mesh), which have time steps; a steady run "
                       "refines between its 'Cycles'");
    if (moving_mesh_parameters.enabled())
      {
        if (cycles > 1)
          throw InputError("Stokes/Mesh refinement/Cycles",
                           "a moving-mesh run has no cycles: Cycles must be 1 (adapt its mesh with 'Refine every')");
        for (const auto id : moving_mesh_parameters.free_surfaces)
          if (boundary_conditions.no_slip.count(id) || boundary_conditions.prescribed.count(id) ||
              boundary_conditions.free_slip.count(id) || boundary_conditions.traction.count(id) ||
              boundary_conditions.navier_slip.count(id))
            throw InputError("Stokes/Moving mesh/Free surfaces",
                             "boundary " + std::to_string(id) +
                               " also has a velocity or traction condition under 'Boundary conditions'; "
                               "a free surface is traction-free apart from its surface tension");
        if (!mesh.periodic_pairs().empty())
          throw InputError("Stokes/Moving mesh/Prescribed boundaries",
                           "moving meshes with periodic boundary pairs are not supported");
      }
    if (refine_fraction + coarsen_fraction > 1)
      throw InputError("Stokes/Mesh refinement/Refine fraction",
                       "refine and coarsen fractions must add up to at most 1");

    prm.enter_subsection("Convergence study");
    const std::string name = prm.get("Exact solution");
    exact_boundary_data    = prm.get_bool("Exact boundary data");
    if (name == "expressions")
      {
        auto u = split_list(prm.get("Exact velocity"), ';');
        if (u.size() < dim)
          throw InputError("Stokes/Convergence study/Exact velocity",
                           "needs " + std::to_string(dim) + " expressions separated by ';'");
        u.resize(dim);
        std::string text;
        for (const auto &s : u)
          text += s + "; ";
        exact_expression = parse_expression<dim>("Stokes/Convergence study/Exact velocity",
                                                 text + prm.get("Exact pressure"), dim + 1);
        // Exact gradients by fourth-order differences: step 1e-3 leaves a
        // truncation error of order 1e-12 and a round-off error of 1e-13 (the
        // default step 1e-8 gives 1e-8, above the H1 errors at round-off).
        exact_expression->set_formula(FunctionParser<dim>::FourthOrder);
        exact_expression->set_h(1e-3);
        exact = std::make_unique<ExpressionSolution<dim>>(exact_expression);
      }
    else if (name != "none")
      {
        if (!ExactSolutionRegistry<dim>::all().count(name))
          throw InputError("Stokes/Convergence study/Exact solution",
                           "'" + name + "' is not available in " + std::to_string(dim) + "D");
        exact = ExactSolutionRegistry<dim>::create(name);
        // Named solutions are derived for a constant viscosity.
        constant_viscosity = viscosity_expression->value(Point<dim>());
        if (std::abs(viscosity_expression->value(Point<dim>::unit_vector(0)) - constant_viscosity) > 0)
          throw InputError("Stokes/Viscosity", "named exact solutions need a constant viscosity");
      }
    prm.leave_subsection();
    prm.leave_subsection();

    // What a restart may change: the end, output and checkpoint settings; nothing that alters the state.
    fingerprint = parameter_fingerprint(prm, {"Model", "Dimension", "Mesh/", "Boundary conditions/", "Stokes/"},
                                        {"Stokes/Moving mesh/End time", "Stokes/Moving mesh/Output interval",
                                         "Stokes/Checkpoint/"});
    resume_from = checkpoint::resume_point(prm.get("Output directory"), checkpoint_parameters.resume, fingerprint,
                                           "Stokes/Checkpoint/Resume",
                                           "the end time and the output interval of 'Moving mesh', the output and "
                                           "the checkpoint settings");
  }

  template <int dim>
  typename StokesModel<dim>::Errors
  StokesModel<dim>::compute_errors(const StokesSolver<dim> &solver) const
  {
    Errors                            e;
    const DoFHandler<dim>            &dof   = solver.get_dof_handler();
    const auto                       &tria  = dof.get_triangulation();
    const QGauss<dim>                 quadrature(velocity_degree + 2);
    const ComponentSelectFunction<dim> velocity_mask(std::make_pair(0, dim), dim + 1);
    const ComponentSelectFunction<dim> pressure_mask(dim, dim + 1);
    Vector<double>                    cellwise(tria.n_active_cells());

    VectorTools::integrate_difference(*mapping, dof, solver.solution(), *exact, cellwise, quadrature,
                                      VectorTools::L2_norm, &velocity_mask);
    e.velocity_l2 = VectorTools::compute_global_error(tria, cellwise, VectorTools::L2_norm);
    VectorTools::integrate_difference(*mapping, dof, solver.solution(), *exact, cellwise, quadrature,
                                      VectorTools::H1_seminorm, &velocity_mask);
    e.velocity_h1 = VectorTools::compute_global_error(tria, cellwise, VectorTools::H1_seminorm);

    // The pressure is compared up to a constant when the problem fixes it only so.
    typename StokesSolver<dim>::BlockVector shifted(solver.owned_partitioning(),
                                                    solver.get_dof_handler().get_communicator());
    shifted = solver.solution();
    if (solver.pressure_has_nullspace())
      {
        // mean of the exact pressure
        FEValues<dim> fe_values(*mapping, solver.get_fe(), quadrature, update_quadrature_points | update_JxW_values);
        double        integral = 0, volume = 0;
        for (const auto &cell : dof.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fe_values.reinit(cell);
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                {
                  integral += exact->value(fe_values.quadrature_point(q), dim) * fe_values.JxW(q);
                  volume += fe_values.JxW(q);
                }
            }
        integral = Utilities::MPI::sum(integral, dof.get_communicator());
        volume   = Utilities::MPI::sum(volume, dof.get_communicator());
        const double mean_h =
          VectorTools::compute_mean_value(*mapping, dof, quadrature, solver.solution(), dim);
        shifted.block(1).add(integral / volume - mean_h);
      }
    typename StokesSolver<dim>::BlockVector ghosted(solver.owned_partitioning(), solver.relevant_partitioning(),
                                                    dof.get_communicator());
    ghosted = shifted;
    VectorTools::integrate_difference(*mapping, dof, ghosted, *exact, cellwise, quadrature,
                                      VectorTools::L2_norm, &pressure_mask);
    e.pressure_l2 = VectorTools::compute_global_error(tria, cellwise, VectorTools::L2_norm);
    return e;
  }

  template <int dim>
  void
  StokesModel<dim>::check_boundary_ids(const Triangulation<dim> &triangulation) const
  {
    const std::vector<types::boundary_id> present = triangulation.get_boundary_ids();
    std::string                           list;
    for (const auto id : present)
      list += (list.empty() ? "" : ", ") + std::to_string(id);
    auto check = [&](const std::set<types::boundary_id> &ids, const std::string &entry) {
      for (const auto id : ids)
        if (std::find(present.begin(), present.end(), id) == present.end())
          throw InputError("Boundary conditions/" + entry,
                           "boundary id " + std::to_string(id) + " does not occur in the mesh (" +
                             mesh.description() + "), whose boundary ids are " + list);
    };
    check(boundary_conditions.no_slip, "No-slip boundaries");
    check(boundary_conditions.prescribed, "Prescribed velocity boundaries");
    check(boundary_conditions.free_slip, "Free-slip boundaries");
    check(boundary_conditions.traction, "Traction boundaries");
    check(boundary_conditions.navier_slip, "Navier-slip boundaries");
  }

  template <int dim>
  void
  StokesModel<dim>::mark_cells(const StokesSolver<dim>                   &solver,
                               parallel::distributed::Triangulation<dim> &triangulation) const
  {
    if (adaptive)
      {
        Vector<float> indicators(triangulation.n_active_cells());
        const FEValuesExtractors::Vector velocities(0);
        KellyErrorEstimator<dim>::estimate(*mapping, solver.get_dof_handler(), QGauss<dim - 1>(velocity_degree + 1),
                                           {}, solver.solution(), indicators,
                                           solver.get_fe().component_mask(velocities));
        parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
          triangulation, indicators, refine_fraction, coarsen_fraction);
      }
    else
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          cell->set_refine_flag();
    clamp_refinement_flags(triangulation, min_level, max_level);
  }

  template <int dim>
  void
  StokesModel<dim>::refine(StokesSolver<dim> &solver, parallel::distributed::Triangulation<dim> &triangulation,
                           MovingMesh<dim> *moving_mesh, const double time)
  {
    mark_cells(solver, triangulation);

    parallel::distributed::SolutionTransfer<dim, typename StokesSolver<dim>::BlockVector> transfer(
      solver.get_dof_handler());
    triangulation.prepare_coarsening_and_refinement();
    transfer.prepare_for_coarsening_and_refinement(solver.solution());
    if (moving_mesh)
      moving_mesh->prepare_for_refinement();
    triangulation.execute_coarsening_and_refinement();
    if (moving_mesh)
      moving_mesh->finish_refinement();
    solver.setup_dofs(time);
    typename StokesSolver<dim>::BlockVector transferred(solver.owned_partitioning(),
                                                        triangulation.get_communicator());
    transfer.interpolate(transferred);
    solver.set_solution(transferred);
  }

  template <int dim>
  void
  StokesModel<dim>::output(const StokesSolver<dim> &solver, const double time_or_cycle, RunContext &context)
  {
    if (!field_output.enabled())
      return;
    DataOut<dim> data_out;
    data_out.attach_dof_handler(solver.get_dof_handler());
    std::vector<std::string> names(dim, "velocity");
    names.emplace_back("pressure");
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    kinds.push_back(DataComponentInterpretation::component_is_scalar);
    if (!field_output.wants("velocity"))
      std::fill(names.begin(), names.begin() + dim, "unused_velocity");
    if (field_output.wants("velocity") || field_output.wants("pressure"))
      data_out.add_data_vector(solver.solution(), names, DataOut<dim>::type_dof_data, kinds);
    Vorticity<dim> vorticity;
    if (field_output.wants("vorticity"))
      data_out.add_data_vector(solver.solution(), vorticity);
    Vector<float> partition(solver.get_dof_handler().get_triangulation().n_active_cells());
    if (field_output.wants("partition"))
      {
        partition = Utilities::MPI::this_mpi_process(context.communicator());
        data_out.add_data_vector(partition, "partition");
      }
    data_out.build_patches(*mapping, field_output.patch_subdivisions(velocity_degree),
                           DataOut<dim>::curved_inner_cells);
    field_output.write(data_out, time_or_cycle, context);
  }

  template <int dim>
  void
  StokesModel<dim>::run(RunContext &context)
  {
    std::ostream &log = context.log();
    parallel::distributed::Triangulation<dim> triangulation(
      context.communicator(), parallel_consistent_smoothing<dim>());
    // A checkpoint's refinement is loaded onto the coarse mesh.
    if (resume_from)
      mesh.create_coarse(triangulation);
    else
      mesh.create(triangulation);
    reference_mapping = std::make_unique<MappingQ<dim>>(mesh.mapping_degree(velocity_degree));
    mapping           = reference_mapping.get();

    // A named exact solution supplies the body force and the velocity on the
    // prescribed boundaries (and the traction on traction boundaries).
    if (exact && exact_boundary_data)
      {
        boundary_conditions.prescribed_velocity =
          std::shared_ptr<Function<dim>>(exact.get(), [](Function<dim> *) {});
        if (!exact_expression)
          boundary_conditions.traction_function = [this](const Point<dim> &x, const Tensor<1, dim> &n) {
            return exact->traction(x, n, constant_viscosity);
          };
      }
    check_boundary_ids(triangulation);

    typename StokesSolver<dim>::Data data;
    data.viscosity = [this](const Point<dim> &x) { return viscosity_expression->value(x); };
    if (exact && !exact_expression && exact_boundary_data)
      data.body_force = [this](const Point<dim> &x) { return exact->body_force(x, constant_viscosity); };
    else
      data.body_force = [this](const Point<dim> &x) {
        Tensor<1, dim> f;
        for (unsigned int d = 0; d < dim; ++d)
          f[d] = body_force_expression->value(x, d);
        return f;
      };

    if (anisotropic_expression)
      {
        data.anisotropic_viscosity = [this](const Point<dim> &x) { return anisotropic_expression->value(x); };
        data.order_tensor          = [this](const Point<dim> &x) { return order_tensor(x); };
        // The exact solution also balances the anisotropic stress: add
        // -div(c (q : eps(u)) q), by central differences of the exact gradient.
        if (exact && !exact_expression && exact_boundary_data)
          data.body_force = [this](const Point<dim> &x) {
            Tensor<1, dim> f = exact->body_force(x, constant_viscosity);
            const double   h = 1e-5;
            for (unsigned int j = 0; j < dim; ++j)
              {
                Point<dim> xp = x, xm = x;
                xp[j] += h;
                xm[j] -= h;
                const SymmetricTensor<2, dim> sp = anisotropic_stress(xp), sm = anisotropic_stress(xm);
                for (unsigned int i = 0; i < dim; ++i)
                  f[i] -= (sp[i][j] - sm[i][j]) / (2 * h);
              }
            return f;
          };
      }

    if (moving_mesh_parameters.enabled())
      {
        run_moving(context, triangulation, data);
        return;
      }
    StokesSolver<dim> solver(triangulation, *mapping, velocity_degree, boundary_conditions,
                             mesh.periodic_pairs(), solver_parameters);

    log << "  mesh: " << mesh.description() << ", " << triangulation.n_global_active_cells()
        << " cells, mapping degree " << mesh.mapping_degree(velocity_degree) << "; Q"
        << velocity_degree << "/Q" << velocity_degree - 1 << " elements; "
        << solver_parameters.description(dim)
        << "; " << cycles << (adaptive ? " adaptive" : " global") << " cycle(s)" << std::endl;

    Statistics &stats = context.statistics();
    Errors       previous{};
    double       previous_dofs = 0;
    Timer        wall;
    for (unsigned int cycle = 0; cycle < cycles; ++cycle)
      {
        Timer timer;
        if (cycle == 0)
          solver.setup_dofs();
        else
          refine(solver, triangulation);
        const double setup_time = timer.wall_time();
        timer.restart();
        solver.assemble(data);
        const double assembly_time = timer.wall_time();
        timer.restart();
        const StokesSolveReport report = solver.solve();
        const double solve_time = timer.wall_time();

        const double dofs = solver.n_dofs();
        stats.add("Cycle", cycle);
        stats.add("Cells", double(triangulation.n_global_active_cells()));
        stats.add("DoFs", dofs);
        log << "cycle " << cycle << "/" << cycles - 1 << ": " << triangulation.n_global_active_cells() << " cells, "
            << solver.n_dofs() << " DoFs; " << report.outer_iterations << " outer iterations ("
            << report.inner_velocity_iterations << " velocity, " << report.inner_schur_iterations
            << " Schur inner)";
        if (exact)
          {
            const Errors e = compute_errors(solver);
            // Observed rates in terms of h ~ DoFs^(-1/dim).
            auto rate = [&](double now, double before) {
              return cycle == 0 ? std::nan("") : -dim * std::log(now / before) / std::log(dofs / previous_dofs);
            };
            stats.add("u L2 error", e.velocity_l2);
            stats.add("u L2 rate", rate(e.velocity_l2, previous.velocity_l2));
            stats.add("u H1 error", e.velocity_h1);
            stats.add("u H1 rate", rate(e.velocity_h1, previous.velocity_h1));
            stats.add("p L2 error", e.pressure_l2);
            stats.add("p L2 rate", rate(e.pressure_l2, previous.pressure_l2));
            log << std::scientific << std::setprecision(3) << "; errors u L2 " << e.velocity_l2 << ", u H1 "
                << e.velocity_h1 << ", p L2 " << e.pressure_l2 << std::defaultfloat;
            previous = e;
          }
        // ETA: the cost of a cycle grows with its DoFs by the last observed factor.
        const double cycle_time = setup_time + assembly_time + solve_time;
        if (cycle + 1 < cycles)
          {
            const double growth = cycle > 0 ? dofs / previous_dofs : std::pow(2.0, dim);
            double       eta = 0, factor = 1;
            for (unsigned int k = cycle + 1; k < cycles; ++k)
              eta += cycle_time * (factor *= growth);
            log << "; " << format_duration(cycle_time) << ", ETA " << format_duration(eta);
          }
        log << std::endl;
        stats.add("Outer iterations", report.outer_iterations);
        stats.add("Inner velocity iterations", report.inner_velocity_iterations);
        stats.add("Setup time", setup_time);
        stats.add("Assembly time", assembly_time);
        stats.add("Solve time", solve_time);
        stats.add("Preconditioner setup time", report.preconditioner_setup_time);
        stats.add("Iteration time", report.iteration_time);
        stats.add("Wall time", wall.wall_time());
        Utilities::System::MemoryStats memory;
        Utilities::System::get_memory_stats(memory);
        stats.add("Peak memory per process (MB)",
                  Utilities::MPI::max(double(memory.VmHWM) / 1024., context.communicator()));
        stats.end_row();
        previous_dofs = dofs;
        output(solver, cycle, context);
      }

    if (exact)
      {
        stats.write_csv(context.output_directory() / "convergence.csv");
        if (context.is_root() && std::filesystem::exists("/usr/bin/python3"))
          {
            const std::string command = "/usr/bin/python3 " TOPOFEM_SOURCE_DIR "/scripts/plot_convergence.py '" +
                                        context.output_directory().string() + "' > /dev/null 2>&1";
            if (std::system(command.c_str()) != 0)
              log << "  (could not draw the convergence plots: " << command << ")" << std::endl;
          }
        if (!field_output.enabled())
          context.set_main_result("convergence.csv");
      }
  }

  template <int dim>
  void
  StokesModel<dim>::set_time(const double t)
  {
    for (FunctionParser<dim> *f : {viscosity_expression.get(), body_force_expression.get(),
                                   anisotropic_expression.get(), director_expression.get(), exact_expression.get()})
      if (f)
        f->set_time(t);
    if (exact)
      exact->set_time(t);
  }

  template <int dim>
  void
  StokesModel<dim>::run_moving(RunContext &context, parallel::distributed::Triangulation<dim> &triangulation,
                               typename StokesSolver<dim>::Data &data)
  {
    std::ostream               &log = context.log();
    const MovingMeshParameters &motion = moving_mesh_parameters;
    MovingMesh<dim> moving_mesh(triangulation, *reference_mapping, mesh.mapping_degree(velocity_degree), motion);
    moving_mesh.setup(0);
    mapping = &moving_mesh.mapping();
    StokesSolver<dim> solver(triangulation, *mapping, velocity_degree, boundary_conditions, mesh.periodic_pairs(),
                             solver_parameters);
    const double dt = motion.time_step;
    if (motion.surface_tension > 0)
      {
        data.surface_tension_boundaries = motion.free_surfaces;
        data.surface_tension            = motion.surface_tension;
        data.surface_tension_step       = dt;
      }

    log << "  mesh: " << mesh.description() << ", " << triangulation.n_global_active_cells() << " cells; Q"
        << velocity_degree << "/Q" << velocity_degree - 1 << " elements; moving mesh (ALE, harmonic extension, Q"
        << mesh.mapping_degree(velocity_degree) << " displacement): " << motion.description() << "; dt " << dt
        << " to t = " << motion.end_time;
    if (refine_every > 0)
      log << "; mesh " << (adaptive ? "adapted (Kelly, velocity)" : "refined globally") << " every " << refine_every
          << " steps, levels " << min_level << " to " << max_level;
    log << std::endl;

    // The quality of the current mesh, computed once per mesh position.
    typename MovingMesh<dim>::Quality quality = moving_mesh.quality();
    double                            initial_volume = quality.volume;
    Statistics                     &stats   = context.statistics();
    Progress                        progress(log, 0, motion.end_time);
    Timer                           wall;
    double                          wall_before = 0; // of the run before a restart
    using BlockVector = typename StokesSolver<dim>::BlockVector;
    BlockVector                     previous;
    double                          next_output = 0;
    auto solve_at = [&](const double t, const unsigned int step) {
      set_time(t);
      solver.setup_dofs(t);
      if (step > 0)
        solver.set_solution(previous); // the last step's flow: the initial guess
      solver.assemble(data);
      const StokesSolveReport report = solver.solve();
      previous.reinit(solver.owned_partitioning(), triangulation.get_communicator());
      previous = solver.solution();

      stats.add("Step", step);
      stats.add("Time", t);
      stats.add("Volume", quality.volume);
      stats.add("Relative volume change", (quality.volume - initial_volume) / initial_volume);
      stats.add("Min Jacobian ratio", quality.minimum_jacobian_ratio);
      stats.add("Max distortion", quality.maximum_distortion);
      stats.add("Max nodal velocity", solver.solution().block(0).linfty_norm());
      if (refine_every > 0)
        stats.add("Cells", double(triangulation.n_global_active_cells()));
      if (motion.surface_mode > 0)
        {
          const auto [a, b] = moving_mesh.surface_mode(motion.surface_mode);
          stats.add("Surface mode cos", a);
          stats.add("Surface mode sin", b);
        }
      if (exact)
        {
          const Errors e = compute_errors(solver);
          stats.add("u L2 error", e.velocity_l2);
          stats.add("u H1 error", e.velocity_h1);
          stats.add("p L2 error", e.pressure_l2);
        }
      stats.add("Outer iterations", report.outer_iterations);
      stats.add("Wall time", wall_before + wall.wall_time());
      stats.end_row();
      const bool last = t >= motion.end_time * (1 - 1e-12);
      if (last || t >= next_output * (1 - 1e-12))
        {
          output(solver, t, context);
          while (next_output <= t * (1 + 1e-12))
            next_output += motion.output_interval > 0 ? motion.output_interval : motion.time_step;
        }
    };

    double       t    = 0;
    unsigned int step = 0;
    const MPI_Comm communicator = triangulation.get_communicator();
    // The state after the solve of `step`: mesh, displacement and flow (deal.II's serialization
    // with the triangulation), the loop's scalars, the statistics and the output index.
    auto write_checkpoint = [&]() {
      const auto directory = checkpoint::write(context.output_directory(), step, communicator, [&](const auto &directory) {
        moving_mesh.prepare_for_serialization(); // first: restored first
        parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(solver.get_dof_handler());
        flow_transfer.prepare_for_serialization(solver.solution());
        triangulation.save((directory / "mesh").string());
        if (!context.is_root())
          return;
        checkpoint::verify_triangulation_data(directory / "mesh", triangulation.n_global_active_cells());
        write_file_atomically(directory / "state.txt", [&](std::ostream &out) {
          out << std::setprecision(17) << t << ' ' << step << ' ' << next_output << ' ' << initial_volume << ' '
              << wall_before + wall.wall_time() << '\n';
        });
        write_file_atomically(directory / "statistics.txt", [&](std::ostream &out) { stats.save(out); });
        write_file_atomically(directory / "output.txt", [&](std::ostream &out) { field_output.save(out); });
        write_fingerprint(directory / "parameters.txt", fingerprint);
      });
      log << "  checkpoint at t = " << t << ", step " << step << ": " << directory.string() << std::endl;
    };
    // Adapts the mesh at the current time, after the step's statistics and checkpoint: the
    // displacement and the flow move to the new mesh, and the flow is solved again there (the
    // quasi-static flow of the same shape); no statistics row.
    auto adapt_mesh = [&]() {
      refine(solver, triangulation, &moving_mesh, t);
      solver.assemble(data);
      solver.solve();
      previous.reinit(solver.owned_partitioning(), communicator);
      previous = solver.solution();
      quality = moving_mesh.quality();
    };
    auto adaptation_due = [&]() {
      return refine_every > 0 && step > 0 && step % refine_every == 0 && t < motion.end_time * (1 - 1e-12);
    };
    unsigned int last_checkpoint      = std::numeric_limits<unsigned int>::max();
    double       last_checkpoint_wall = 0;
    if (resume_from)
      {
        std::ifstream in(*resume_from / "state.txt");
        in >> t >> step >> next_output >> initial_volume >> wall_before;
        if (!in)
          throw std::runtime_error("the checkpoint " + resume_from->string() + " is unreadable (state.txt)");
        triangulation.load((*resume_from / "mesh").string());
        checkpoint::verify_triangulation_data(*resume_from / "mesh", triangulation.n_global_active_cells());
        moving_mesh.deserialize(); // the geometry, before anything is assembled on it
        set_time(t);
        solver.setup_dofs(t);
        BlockVector flow(solver.owned_partitioning(), communicator);
        parallel::distributed::SolutionTransfer<dim, BlockVector> flow_transfer(solver.get_dof_handler());
        flow_transfer.deserialize(flow);
        solver.set_solution(flow);
        previous.reinit(solver.owned_partitioning(), communicator);
        previous = solver.solution();
        quality  = moving_mesh.quality();
        std::ifstream statistics(*resume_from / "statistics.txt"), frames(*resume_from / "output.txt");
        stats.restore(statistics);
        field_output.restore(frames, context);
        last_checkpoint = step;
        log << "  resumed from the checkpoint " << resume_from->string() << " at t = " << t << ", step " << step
            << std::endl;
        // A checkpoint holds the step's state before its adaptation: the resumed run adapts
        // here as the uninterrupted run did after writing it, by the same code.
        if (adaptation_due())
          adapt_mesh();
      }
    else
      solve_at(t, step);
    while (t < motion.end_time * (1 - 1e-12))
      {
        const double step_size = std::min(dt, motion.end_time - t);
        moving_mesh.compute_velocity(t, solver.get_dof_handler(), solver.solution(), false);
        moving_mesh.advance(t, step_size);
        t += step_size;
        ++step;
        quality = moving_mesh.quality();
        if (const std::string degraded =
              motion.degradation(quality.minimum_jacobian_ratio, quality.maximum_distortion);
            !degraded.empty())
          {
            std::ostringstream why;
            why << "the moving mesh degraded at t = " << t << ": " << degraded
                << ". The last valid state, at t = " << t - step_size
                << ", is in the output; use a smaller deformation or the other 'Extension' (remeshing is not available yet).";
            stats.write_csv(context.output_directory() / "statistics.csv");
            throw std::runtime_error(why.str());
          }
        solve_at(t, step);
        progress.report(step, t, step_size, t >= motion.end_time * (1 - 1e-12));
        if (checkpoint_parameters.due(step, wall.wall_time() - last_checkpoint_wall, communicator))
          {
            write_checkpoint();
            last_checkpoint      = step;
            last_checkpoint_wall = wall.wall_time();
          }
        if (adaptation_due())
          adapt_mesh();
      }
    if (checkpoint_parameters.enabled() && last_checkpoint != step)
      write_checkpoint();
    stats.write_csv(context.output_directory() / "statistics.csv");
    if (!field_output.enabled())
      context.set_main_result("statistics.csv");
  }
} // namespace topofem
