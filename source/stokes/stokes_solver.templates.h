#pragma once
// Implementation of StokesSolver; instantiated in stokes_solver_2d.cc and _3d.cc.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/fem/dof_numbering.h>
#include <topofem/stokes/stokes_solver.h>

#include <numeric>
#include <sstream>

namespace topofem
{
  using namespace dealii;

  namespace internal
  {
    // Block upper-triangular preconditioner for [A B^T; B 0]:
    //   P = [A B^T; 0 -S],  S ~ M_p(1/eta) (spectrally equivalent to the Schur
    //   complement B A^-1 B^T for Stokes), applied as
    //   z_p = -S^-1 r_p,  z_u = A^-1 (r_u - B^T z_p).
    // With exact inner solves FGMRES converges in two iterations; with one AMG
    // V-cycle for A^-1 the count is mesh independent.
    class BlockSchurPreconditioner : public Subscriptor
    {
    public:
      BlockSchurPreconditioner(const TrilinosWrappers::BlockSparseMatrix &system,
                               const TrilinosWrappers::SparseMatrix      &pressure_mass,
                               const TrilinosWrappers::PreconditionAMG   &velocity_amg,
                               const TrilinosWrappers::PreconditionJacobi &mass_jacobi,
                               const bool                                 cg_velocity_block,
                               const bool                                 diagonal_schur)
        : system(system)
        , pressure_mass(pressure_mass)
        , velocity_amg(velocity_amg)
        , mass_jacobi(mass_jacobi)
        , cg_velocity_block(cg_velocity_block)
        , diagonal_schur(diagonal_schur)
      {}

      void
      vmult(TrilinosWrappers::MPI::BlockVector &dst, const TrilinosWrappers::MPI::BlockVector &src) const
      {
        if (diagonal_schur)
          {
            mass_jacobi.vmult(dst.block(1), src.block(1));
            dst.block(1) *= -1.0;
            schur_iterations += 1;
          }
        else
        {
          SolverControl control(1000, 1e-3 * src.block(1).l2_norm());
          SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
          dst.block(1) = 0;
          if (src.block(1).l2_norm() > 0)
            cg.solve(pressure_mass, dst.block(1), src.block(1), mass_jacobi);
          schur_iterations += control.last_step();
          dst.block(1) *= -1.0;
        }
        TrilinosWrappers::MPI::Vector &rhs = velocity_work_vector(rhs_u, src);
        rhs = src.block(0);
        system.block(0, 1).vmult(velocity_work_vector(tmp_u, src), dst.block(1));
        rhs.add(-1.0, tmp_u);
        if (cg_velocity_block)
          {
            SolverControl control(1000, 1e-2 * rhs.l2_norm());
            SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
            dst.block(0) = 0;
            cg.solve(system.block(0, 0), dst.block(0), rhs, velocity_amg);
            velocity_iterations += control.last_step();
          }
        else
          {
            velocity_amg.vmult(dst.block(0), rhs);
            velocity_iterations += 1;
          }
      }

      mutable unsigned int velocity_iterations = 0, schur_iterations = 0;

    private:
      // Sized on first use: the block layout is known only from the first vector.
      static TrilinosWrappers::MPI::Vector &
      velocity_work_vector(TrilinosWrappers::MPI::Vector &work, const TrilinosWrappers::MPI::BlockVector &src)
      {
        if (work.size() != src.block(0).size())
          work.reinit(src.block(0));
        return work;
      }

      const TrilinosWrappers::BlockSparseMatrix  &system;
      const TrilinosWrappers::SparseMatrix       &pressure_mass;
      const TrilinosWrappers::PreconditionAMG    &velocity_amg;
      const TrilinosWrappers::PreconditionJacobi &mass_jacobi;
      const bool                                  cg_velocity_block;
      const bool                                  diagonal_schur;
      mutable TrilinosWrappers::MPI::Vector       tmp_u, rhs_u;
    };
  } // namespace internal

  template <int dim>
  StokesSolver<dim>::StokesSolver(const parallel::distributed::Triangulation<dim> &triangulation,
                                  const Mapping<dim>                              &mapping,
                                  const unsigned int                               velocity_degree,
                                  const VelocityBoundaryConditions<dim> &boundary_conditions,
                                  const std::vector<PeriodicPair>       &periodic_pairs,
                                  const StokesSolverParameters          &parameters)
    : communicator(triangulation.get_communicator())
    , triangulation(triangulation)
    , mapping(mapping)
    , boundary_conditions(boundary_conditions)
    , periodic_pairs(periodic_pairs)
    , parameters(parameters)
    , fe(FE_Q<dim>(velocity_degree), dim, FE_Q<dim>(velocity_degree - 1), 1)
    , dof_handler(triangulation)
  {}

  template <int dim>
  void
  StokesSolver<dim>::make_constraints(const double time)
  {
    const IndexSet relevant_dofs = DoFTools::extract_locally_relevant_dofs(dof_handler);
    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    for (const PeriodicPair &pair : periodic_pairs)
      DoFTools::make_periodicity_constraints(dof_handler, pair.boundary_1, pair.boundary_2,
                                             pair.direction, constraints);

    const FEValuesExtractors::Vector velocities(0);
    const ComponentMask              velocity_mask = fe.component_mask(velocities);
    const Functions::ZeroFunction<dim> zero(dim + 1);
    for (const types::boundary_id id : boundary_conditions.no_slip)
      VectorTools::interpolate_boundary_values(mapping, dof_handler, id, zero, constraints, velocity_mask);
    if (!boundary_conditions.prescribed.empty())
      {
        boundary_conditions.prescribed_velocity->set_time(time);
        for (const types::boundary_id id : boundary_conditions.prescribed)
          VectorTools::interpolate_boundary_values(mapping, dof_handler, id,
                                                   *boundary_conditions.prescribed_velocity,
                                                   constraints, velocity_mask);
      }
    if (const auto ids = boundary_conditions.no_normal_flux(); !ids.empty())
      VectorTools::compute_no_normal_flux_constraints(dof_handler, 0, ids, constraints, mapping);

    // The pressure is fixed only by traction (or natural) boundaries.
    std::set<types::boundary_id> constrained = boundary_conditions.no_slip;
    constrained.insert(boundary_conditions.prescribed.begin(), boundary_conditions.prescribed.end());
    constrained.insert(boundary_conditions.free_slip.begin(), boundary_conditions.free_slip.end());
    constrained.insert(boundary_conditions.navier_slip.begin(), boundary_conditions.navier_slip.end());
    for (const PeriodicPair &pair : periodic_pairs)
      {
        constrained.insert(pair.boundary_1);
        constrained.insert(pair.boundary_2);
      }
    pressure_nullspace = true;
    for (const types::boundary_id id : triangulation.get_boundary_ids())
      if (!constrained.count(id))
        pressure_nullspace = false;

    find_translation_modes();
    pinned_velocity_dofs.clear();
    for (const unsigned int d : translation_directions)
        {
          // Pin one unconstrained velocity DoF of component d (the mean is
          // removed after the solve), chosen on rank 0 and known to all: the
          // matrix becomes nonsingular and the AMG hierarchy well posed.
          types::global_dof_index pin = numbers::invalid_dof_index;
          if (Utilities::MPI::this_mpi_process(communicator) == 0)
            for (const auto i : velocity_component_dofs[d])
              if (!constraints.is_constrained(i))
                {
                  pin = i;
                  break;
                }
          pin = Utilities::MPI::broadcast(communicator, pin, 0);
          if (relevant_dofs.is_element(pin) && !constraints.is_constrained(pin))
            constraints.add_line(pin);
          pinned_velocity_dofs.push_back(pin);
        }

    // A direct solver needs a nonsingular matrix: pin the first pressure DoF
    // (mean-zero normalisation follows the solve).
    pinned_pressure_dof = numbers::invalid_dof_index;
    if (pressure_nullspace && parameters.direct)
      {
        pinned_pressure_dof = owned[0].size();
        if (relevant_dofs.is_element(pinned_pressure_dof) && !constraints.is_constrained(pinned_pressure_dof))
          constraints.add_line(pinned_pressure_dof);
      }
    constraints.close();
  }

  template <int dim>
  void
  StokesSolver<dim>::find_translation_modes()
  {
    std::set<types::boundary_id> periodic;
    for (const PeriodicPair &pair : periodic_pairs)
      {
        periodic.insert(pair.boundary_1);
        periodic.insert(pair.boundary_2);
      }
    std::vector<double> free(dim, 1.0);
    const QGauss<dim - 1> face_quadrature(2);
    FEFaceValues<dim>     face_values(mapping, fe, face_quadrature, update_normal_vectors);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->at_boundary(f) && !periodic.count(cell->face(f)->boundary_id()))
            {
              const types::boundary_id id = cell->face(f)->boundary_id();
              // Traction (and natural) boundaries leave translations free; wall friction does not.
              const bool navier_slip = boundary_conditions.navier_slip.count(id);
              if (navier_slip && boundary_conditions.slip_friction > 0)
                {
                  std::fill(free.begin(), free.end(), 0.0);
                  continue;
                }
              if (!boundary_conditions.free_slip.count(id) && !navier_slip)
                {
                  if (boundary_conditions.no_slip.count(id) || boundary_conditions.prescribed.count(id))
                    std::fill(free.begin(), free.end(), 0.0);
                  continue;
                }
              face_values.reinit(cell, f);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                for (unsigned int d = 0; d < dim; ++d)
                  if (std::abs(face_values.normal_vector(q)[d]) > 1e-8)
                    free[d] = 0;
            }
    translation_directions.clear();
    for (unsigned int d = 0; d < dim; ++d)
      if (Utilities::MPI::min(free[d], communicator) > 0)
        translation_directions.push_back(d);
  }

  template <int dim>
  template <typename VectorType>
  void
  StokesSolver<dim>::remove_net_force(VectorType &rhs) const
  {
    // Velocity DoFs come first, so block 0 and the monolithic vector share
    // their indices.
    // The net force is int f (sum_i phi_i = e_d, and the stresses do no net
    // work on a translation), not the sum of the assembled entries: the
    // pinned DoF's entry is not assembled.
    for (unsigned int k = 0; k < translation_directions.size(); ++k)
      {
        const double mean_force = net_body_force[translation_directions[k]] / domain_volume;
        for (const auto i : owned[0])
          if (i != pinned_velocity_dofs[k])
            rhs[i] -= mean_force * translation_weights[k][i];
        rhs.compress(VectorOperation::insert);
      }
  }

  template <int dim>
  void
  StokesSolver<dim>::remove_mean_velocity(BlockVector &solution) const
  {
    for (unsigned int k = 0; k < translation_directions.size(); ++k)
      {
        const unsigned int d    = translation_directions[k];
        const double       mean = (translation_weights[k] * solution.block(0)) / domain_volume;
        for (const auto i : velocity_component_dofs[d])
          solution.block(0)[i] -= mean;
        solution.compress(VectorOperation::insert);
      }
  }

  template <int dim>
  double
  StokesSolver<dim>::wall_friction_dissipation() const
  {
    if (!boundary_conditions.has_wall_friction())
      return 0;
    const QGauss<dim - 1>            face_quadrature(fe.degree + 1); // as the operator's wall term
    FEFaceValues<dim>                face_values(mapping, fe, face_quadrature,
                                                 update_values | update_normal_vectors | update_JxW_values);
    const FEValuesExtractors::Vector velocity(0);
    std::vector<Tensor<1, dim>>      v(face_quadrature.size());
    double                           dissipation = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && boundary_conditions.navier_slip.count(cell->face(f)->boundary_id()))
            {
              face_values.reinit(cell, f);
              face_values[velocity].get_function_values(ghosted_solution, v);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                {
                  const Tensor<1, dim> &n          = face_values.normal_vector(q);
                  const Tensor<1, dim>  tangential = v[q] - (v[q] * n) * n;
                  dissipation += boundary_conditions.slip_friction * (tangential * tangential) * face_values.JxW(q);
                }
            }
    return Utilities::MPI::sum(dissipation, communicator);
  }

  template <int dim>
  void
  StokesSolver<dim>::setup_dofs(const double time)
  {
    velocity_amg.reset();
    mass_jacobi.reset();
    direct_factorisation.reset();
    distribute_dofs_in_mesh_order(dof_handler, fe);
    std::vector<unsigned int> block_of_component(dim + 1, 0);
    block_of_component[dim] = 1;
    DoFRenumbering::component_wise(dof_handler, block_of_component);
    const std::vector<types::global_dof_index> dofs_per_block =
      DoFTools::count_dofs_per_fe_block(dof_handler, block_of_component);
    const types::global_dof_index n_u = dofs_per_block[0], n_p = dofs_per_block[1];

    const IndexSet owned_dofs    = dof_handler.locally_owned_dofs();
    const IndexSet relevant_dofs = DoFTools::extract_locally_relevant_dofs(dof_handler);
    owned    = {owned_dofs.get_view(0, n_u), owned_dofs.get_view(n_u, n_u + n_p)};
    relevant = {relevant_dofs.get_view(0, n_u), relevant_dofs.get_view(n_u, n_u + n_p)};
    velocity_component_dofs.clear();
    for (unsigned int d = 0; d < dim; ++d)
      velocity_component_dofs.push_back(
        DoFTools::extract_dofs(dof_handler, fe.component_mask(FEValuesExtractors::Scalar(d))));

    make_constraints(time);

    // int phi_i for the velocity DoFs of each translation direction.
    translation_weights.clear();
    if (!translation_directions.empty())
      {
        BlockVector        weights(owned, communicator);
        const QGauss<dim>  quadrature = this->quadrature();
        FEValues<dim>      fe_values(mapping, fe, quadrature, update_values | update_JxW_values);
        Vector<double>     cell_vector(fe.n_dofs_per_cell());
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        domain_volume = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fe_values.reinit(cell);
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                domain_volume += fe_values.JxW(q);
            }
        domain_volume = Utilities::MPI::sum(domain_volume, communicator);
        for (unsigned int k = 0; k < translation_directions.size(); ++k)
          {
            const unsigned int d = translation_directions[k];
            weights              = 0;
            for (const auto &cell : dof_handler.active_cell_iterators())
              if (cell->is_locally_owned())
                {
                  fe_values.reinit(cell);
                  cell_vector = 0;
                  for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                    if (fe.system_to_component_index(i).first == d)
                      for (unsigned int q = 0; q < quadrature.size(); ++q)
                        cell_vector(i) += fe_values.shape_value(i, q) * fe_values.JxW(q);
                  cell->get_dof_indices(dofs);
                  constraints.distribute_local_to_global(cell_vector, dofs, weights);
                }
            weights.compress(VectorOperation::add);
            // The pinned DoF's weight is not assembled; the weights of
            // component d sum to |Omega| (sum_i phi_i = e_d).
            const double pinned_weight = domain_volume - weights.block(0).mean_value() * weights.block(0).size();
            if (owned[0].is_element(pinned_velocity_dofs[k]))
              weights.block(0)[pinned_velocity_dofs[k]] = pinned_weight;
            weights.compress(VectorOperation::insert);
            translation_weights.push_back(weights.block(0));
          }
      }

    Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1), mass_coupling(dim + 1, dim + 1);
    for (unsigned int c = 0; c < dim + 1; ++c)
      for (unsigned int d = 0; d < dim + 1; ++d)
        {
          // The symmetric gradient couples all velocity components.
          coupling[c][d]      = (c == dim && d == dim) ? DoFTools::none : DoFTools::always;
          // Preconditioner matrix: the 1/eta pressure mass and, for AMG on
          // component blocks, the velocity block without its inter-component couplings.
          mass_coupling[c][d] = (c == d && (c == dim || parameters.amg_on_component_blocks)) ? DoFTools::always
                                                                                             : DoFTools::none;
        }

    if (parameters.direct)
      {
        DynamicSparsityPattern dsp(relevant_dofs);
        DoFTools::make_sparsity_pattern(dof_handler, coupling, dsp, constraints, false);
        SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs, communicator, relevant_dofs);
        monolithic_matrix.reinit(owned_dofs, owned_dofs, dsp, communicator);
        monolithic_rhs.reinit(owned_dofs, communicator);
        system_matrix.clear();
        preconditioner_matrix.clear();
      }
    else
      {
        BlockDynamicSparsityPattern dsp(relevant);
        DoFTools::make_sparsity_pattern(dof_handler, coupling, dsp, constraints, false);
        SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs, communicator, relevant_dofs);
        system_matrix.reinit(owned, dsp, communicator);

        BlockDynamicSparsityPattern mass_dsp(relevant);
        DoFTools::make_sparsity_pattern(dof_handler, mass_coupling, mass_dsp, constraints, false);
        SparsityTools::distribute_sparsity_pattern(mass_dsp, owned_dofs, communicator, relevant_dofs);
        preconditioner_matrix.reinit(owned, mass_dsp, communicator);
      }
    system_rhs.reinit(owned, communicator);
    owned_solution.reinit(owned, communicator);
    ghosted_solution.reinit(owned, relevant, communicator);
  }

  template <int dim>
  template <typename MatrixType, typename VectorType>
  void
  StokesSolver<dim>::assemble_into(const Data &data, MatrixType &matrix, VectorType &rhs,
                                   const bool matrix_too, const bool with_preconditioner_matrix)
  {
    if (matrix_too)
      matrix = 0;
    rhs = 0;
    if (with_preconditioner_matrix)
      preconditioner_matrix = 0;

    const QGauss<dim>     quadrature = this->quadrature();
    const QGauss<dim - 1> face_quadrature(fe.degree + 1);
    FEValues<dim>         fe_values(mapping, fe, quadrature,
                            update_values | update_gradients | update_quadrature_points |
                              update_JxW_values);
    FEFaceValues<dim>     fe_face_values(mapping, fe, face_quadrature,
                                     update_values | update_quadrature_points |
                                       update_normal_vectors | update_JxW_values);
    const bool            tension = data.surface_tension != 0 && !data.surface_tension_boundaries.empty();
    FEFaceValues<dim>     tension_face_values(mapping, fe, face_quadrature,
                                          tension ? update_gradients | update_normal_vectors | update_JxW_values
                                                  : update_default);

    const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
    const unsigned int n_q           = quadrature.size();
    FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell), cell_preconditioner(dofs_per_cell, dofs_per_cell);
    Vector<double>     cell_rhs(dofs_per_cell);
    std::vector<types::global_dof_index> dof_indices(dofs_per_cell);

    // Every shape function is primitive: phi_k = value_k e_{c_k} for a velocity
    // function, so eps(phi_i) : eps(phi_j) and div phi_i reduce to products of
    // the scalar gradients g_k, and the cell matrix is assembled from them
    // without forming tensors (2 eps_i : eps_j = delta_{c_i c_j} g_i . g_j + g_i[c_j] g_j[c_i]).
    std::vector<unsigned int> component(dofs_per_cell);
    std::vector<unsigned int> velocity_dofs, pressure_dofs;
    for (unsigned int k = 0; k < dofs_per_cell; ++k)
      {
        component[k] = fe.system_to_component_index(k).first;
        (component[k] == dim ? pressure_dofs : velocity_dofs).push_back(k);
      }
    std::vector<Tensor<1, dim>> grad(dofs_per_cell);
    std::vector<double>         value(dofs_per_cell), q_eps(dofs_per_cell);

    const bool anisotropic  = data.cell_coefficients ? data.cell_anisotropic_viscosity
                                                     : bool(data.anisotropic_viscosity) && bool(data.order_tensor);
    const bool extra_stress = data.cell_coefficients ? data.cell_extra_stress : bool(data.extra_stress);
    const bool component_blocks = parameters.amg_on_component_blocks;
    std::vector<typename Data::PointCoefficients> coefficients(n_q);
    net_body_force = Tensor<1, dim>();

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          cell_rhs = 0;
          if (matrix_too)
            cell_matrix = 0;
          if (with_preconditioner_matrix)
            cell_preconditioner = 0;
          if (data.cell_coefficients)
            data.cell_coefficients(cell, coefficients);
          else
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Point<dim> &x        = fe_values.quadrature_point(q);
                coefficients[q].viscosity  = data.viscosity(x);
                coefficients[q].body_force = data.body_force(x);
                if (anisotropic)
                  {
                    coefficients[q].anisotropic_viscosity = data.anisotropic_viscosity(x);
                    coefficients[q].order_tensor          = data.order_tensor(x);
                  }
                if (extra_stress)
                  coefficients[q].extra_stress = data.extra_stress(x);
              }
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const auto  &coefficient = coefficients[q];
              const double JxW         = fe_values.JxW(q);
              const double eta_JxW     = coefficient.viscosity * JxW;
              const double c_JxW       = anisotropic ? coefficient.anisotropic_viscosity * JxW : 0.0;
              net_body_force += coefficient.body_force * JxW;
              for (unsigned int k = 0; k < dofs_per_cell; ++k)
                {
                  value[k] = fe_values.shape_value(k, q);
                  if (matrix_too || extra_stress)
                    grad[k] = fe_values.shape_grad(k, q);
                }
              for (const unsigned int i : velocity_dofs)
                {
                  const unsigned int ci = component[i];
                  cell_rhs(i) += value[i] * coefficient.body_force[ci] * JxW;
                  if (extra_stress)
                    cell_rhs(i) -= (coefficient.extra_stress[ci] * grad[i]) * JxW;
                }
              if (!matrix_too)
                continue;
              if (anisotropic) // q : eps(phi_k) = (Q g_k)[c_k] for symmetric Q
                for (const unsigned int k : velocity_dofs)
                  {
                    double s = 0;
                    for (unsigned int m = 0; m < dim; ++m)
                      s += coefficient.order_tensor[component[k]][m] * grad[k][m];
                    q_eps[k] = s;
                  }
              for (const unsigned int i : velocity_dofs)
                {
                  const unsigned int    ci = component[i];
                  const Tensor<1, dim> &gi = grad[i];
                  for (const unsigned int j : velocity_dofs)
                    {
                      if (j > i)
                        break;
                      const unsigned int cj = component[j];
                      double a = gi[cj] * grad[j][ci];
                      if (ci == cj)
                        a += gi * grad[j];
                      a *= eta_JxW;
                      if (anisotropic)
                        a += c_JxW * q_eps[i] * q_eps[j];
                      cell_matrix(i, j) += a;
                      if (with_preconditioner_matrix && component_blocks && ci == cj)
                        cell_preconditioner(i, j) += a;
                    }
                  const double div_JxW = gi[ci] * JxW;
                  for (const unsigned int j : pressure_dofs)
                    {
                      cell_matrix(i, j) -= div_JxW * value[j];
                      cell_matrix(j, i) -= div_JxW * value[j];
                    }
                }
              if (with_preconditioner_matrix)
                for (const unsigned int i : pressure_dofs)
                  for (const unsigned int j : pressure_dofs)
                    if (j <= i)
                      cell_preconditioner(i, j) += value[i] * value[j] / coefficient.viscosity * JxW;
            }
          // Mirror the lower triangles of the symmetric velocity-velocity and
          // pressure-pressure parts.
          if (matrix_too)
            for (const auto *dofs : {&velocity_dofs, &pressure_dofs})
              for (const unsigned int i : *dofs)
                for (const unsigned int j : *dofs)
                  if (j < i)
                    {
                      cell_matrix(j, i) = cell_matrix(i, j);
                      if (with_preconditioner_matrix)
                        cell_preconditioner(j, i) = cell_preconditioner(i, j);
                    }

          // Navier slip: + beta (P phi_i).(P phi_j) on the wall, P = I - n n.
          if (matrix_too && boundary_conditions.has_wall_friction())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  boundary_conditions.navier_slip.count(cell->face(f)->boundary_id()))
                {
                  fe_face_values.reinit(cell, f);
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    {
                      const Tensor<1, dim> &n        = fe_face_values.normal_vector(q);
                      const double          beta_JxW = boundary_conditions.slip_friction * fe_face_values.JxW(q);
                      for (const unsigned int i : velocity_dofs)
                        for (const unsigned int j : velocity_dofs)
                          {
                            const double phi_i = fe_face_values.shape_value(i, q), phi_j = fe_face_values.shape_value(j, q);
                            // (P e_a).(P e_b) = delta_ab - n_a n_b for the components a, b of i, j.
                            const double projection = (component[i] == component[j] ? 1.0 : 0.0) -
                                                      n[component[i]] * n[component[j]];
                            const double a = beta_JxW * projection * phi_i * phi_j;
                            cell_matrix(i, j) += a;
                            if (with_preconditioner_matrix)
                              cell_preconditioner(i, j) += a;
                          }
                    }
                }
          if (!boundary_conditions.traction.empty())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  boundary_conditions.traction.count(cell->face(f)->boundary_id()))
                {
                  fe_face_values.reinit(cell, f);
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    {
                      const Tensor<1, dim> t = boundary_conditions.traction_function(
                        fe_face_values.quadrature_point(q), fe_face_values.normal_vector(q));
                      for (const unsigned int i : velocity_dofs)
                        cell_rhs(i) += fe_face_values.shape_value(i, q) * t[component[i]] * fe_face_values.JxW(q);
                      net_body_force += t * fe_face_values.JxW(q);
                    }
                }
          if (tension)
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  data.surface_tension_boundaries.count(cell->face(f)->boundary_id()))
                {
                  tension_face_values.reinit(cell, f);
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    {
                      const Tensor<1, dim> &n = tension_face_values.normal_vector(q);
                      const double sigma_JxW  = data.surface_tension * tension_face_values.JxW(q);
                      // Surface gradients P g_k of the scalar shape gradients (P = I - n n).
                      for (const unsigned int k : velocity_dofs)
                        {
                          grad[k] = tension_face_values.shape_grad(k, q);
                          grad[k] -= (grad[k] * n) * n;
                        }
                      for (const unsigned int i : velocity_dofs)
                        {
                          cell_rhs(i) -= sigma_JxW * grad[i][component[i]]; // div_Gamma phi_i
                          if (!matrix_too)
                            continue;
                          for (const unsigned int j : velocity_dofs)
                            if (component[i] == component[j])
                              {
                                const double a = data.surface_tension_step * sigma_JxW * (grad[i] * grad[j]);
                                cell_matrix(i, j) += a;
                                if (with_preconditioner_matrix && component_blocks)
                                  cell_preconditioner(i, j) += a;
                              }
                        }
                    }
                }

          cell->get_dof_indices(dof_indices);
          if (matrix_too)
            constraints.distribute_local_to_global(cell_matrix, cell_rhs, dof_indices, matrix, rhs);
          else
            constraints.distribute_local_to_global(cell_rhs, dof_indices, rhs);
          if (with_preconditioner_matrix)
            constraints.distribute_local_to_global(cell_preconditioner, dof_indices, preconditioner_matrix);
        }
    if (matrix_too)
      matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);
    net_body_force = Utilities::MPI::sum(net_body_force, communicator);
    if (with_preconditioner_matrix)
      preconditioner_matrix.compress(VectorOperation::add);
  }

  template <int dim>
  void
  StokesSolver<dim>::assemble(const Data &data, bool matrix_too)
  {
    // Inhomogeneous constraints lift the boundary values into the right-hand
    // side through the matrix: it is assembled again (its values, and so the
    // preconditioner, do not change).
    const bool new_matrix = matrix_too;
    matrix_too            = matrix_too || constraints.has_inhomogeneities();
    if (new_matrix)
      {
        velocity_amg.reset();
        mass_jacobi.reset();
        direct_factorisation.reset();
      }
    if (parameters.direct)
      assemble_into(data, monolithic_matrix, monolithic_rhs, matrix_too, false);
    else
      assemble_into(data, system_matrix, system_rhs, matrix_too, matrix_too);
  }

  template <int dim>
  void
  StokesSolver<dim>::set_solution(const BlockVector &solution)
  {
    owned_solution   = solution;
    ghosted_solution = owned_solution;
  }

  template <int dim>
  void
  StokesSolver<dim>::normalise_pressure(BlockVector &solution) const
  {
    if (!pressure_nullspace)
      return;
    BlockVector ghosted(owned, relevant, communicator);
    ghosted = solution;
    const double mean =
      VectorTools::compute_mean_value(mapping, dof_handler, QGauss<dim>(fe.degree + 1), ghosted, dim);
    solution.block(1).add(-mean);
  }

  namespace internal
  {
    inline std::string
    failure_message(const SolverControl::NoConvergence &e, const double initial, const double required)
    {
      std::ostringstream s;
      s << "the Stokes solver did not converge in " << e.last_step
        << " iterations: initial residual " << initial << ", final residual " << e.last_residual
        << ", required " << required
        << ". Try 'Solver/Velocity block = CG', more iterations, or a direct solver for small problems.";
      return s.str();
    }
  } // namespace internal

  template <int dim>
  StokesSolveReport
  StokesSolver<dim>::solve_iteratively()
  {
    StokesSolveReport report;
    Timer             timer;

    if (!velocity_amg)
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData amg;
        DoFTools::extract_constant_modes(dof_handler, fe.component_mask(FEValuesExtractors::Vector(0)),
                                         amg.constant_modes);
        amg.elliptic              = true;
        amg.higher_order_elements = true;
        amg.smoother_sweeps       = parameters.amg_smoother_sweeps;
        amg.smoother_type         = parameters.amg_smoother.c_str();
        // Default 1e-4: cheaper hierarchies; measured from a zero initial guess,
        // solve 13.2 -> 8.8 s (2D, 592k DoFs) and 41 -> 34 s (3D, 860k DoFs)
        // against 0.02, for more but cheaper iterations.
        amg.aggregation_threshold = parameters.amg_aggregation_threshold;
        velocity_amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        velocity_amg->initialize(parameters.amg_on_component_blocks ? preconditioner_matrix.block(0, 0)
                                                                    : system_matrix.block(0, 0),
                                 amg);
        mass_jacobi = std::make_unique<TrilinosWrappers::PreconditionJacobi>();
        mass_jacobi->initialize(preconditioner_matrix.block(1, 1));
      }

    report.preconditioner_setup_time = timer.wall_time();
    timer.restart();
    const internal::BlockSchurPreconditioner preconditioner(system_matrix,
                                                            preconditioner_matrix.block(1, 1),
                                                            *velocity_amg, *mass_jacobi,
                                                            parameters.inner_cg(dim),
                                                            parameters.diagonal_schur);

    remove_net_force(system_rhs.block(0));
    // Start from the current solution, made consistent with the constraints.
    constraints.set_zero(owned_solution);
    BlockVector residual(owned, communicator);
    {
      BlockVector initial(owned, communicator);
      initial = owned_solution;
      system_matrix.vmult(residual, initial);
      residual.sadd(-1.0, 1.0, system_rhs);
    }
    report.initial_residual = residual.l2_norm();
    const double required   = parameters.relative_tolerance * system_rhs.l2_norm();

    SolverControl control(parameters.maximum_iterations, std::max(required, 1e-300));
    SolverFGMRES<BlockVector> solver(control, SolverFGMRES<BlockVector>::AdditionalData(100));
    try
      {
        if (report.initial_residual > required)
          solver.solve(system_matrix, owned_solution, system_rhs, preconditioner);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        throw std::runtime_error(internal::failure_message(e, report.initial_residual, required));
      }
    report.iteration_time            = timer.wall_time();
    report.outer_iterations          = report.initial_residual > required ? control.last_step() : 0;
    report.final_residual            = report.initial_residual > required ? control.last_value() : report.initial_residual;
    report.inner_velocity_iterations = preconditioner.velocity_iterations;
    report.inner_schur_iterations    = preconditioner.schur_iterations;

    constraints.distribute(owned_solution);
    remove_mean_velocity(owned_solution);
    normalise_pressure(owned_solution);
    ghosted_solution = owned_solution;
    return report;
  }

  template <int dim>
  StokesSolveReport
  StokesSolver<dim>::solve_directly()
  {
    StokesSolveReport             report;
    TrilinosWrappers::MPI::Vector x(monolithic_rhs);
    Timer                         timer;
    if (!direct_factorisation)
      {
        // MUMPS factorises the indefinite saddle-point matrix robustly (KLU
        // loses accuracy on it beyond some 10^4 unknowns); the factorisation is
        // kept while the matrix is.
        direct_control       = std::make_unique<SolverControl>(1, 0);
        direct_factorisation = std::make_unique<TrilinosWrappers::SolverDirect>(
          *direct_control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Mumps"));
        direct_factorisation->initialize(monolithic_matrix);
      }
    report.preconditioner_setup_time = timer.wall_time();
    timer.restart();
    remove_net_force(monolithic_rhs);
    direct_factorisation->solve(x, monolithic_rhs);
    report.iteration_time = timer.wall_time();
    for (const auto i : x.locally_owned_elements())
      owned_solution(i) = x(i);
    owned_solution.compress(VectorOperation::insert);
    constraints.distribute(owned_solution);
    remove_mean_velocity(owned_solution);
    normalise_pressure(owned_solution);
    ghosted_solution = owned_solution;
    report.outer_iterations = 1;
    return report;
  }

  template <int dim>
  StokesSolveReport
  StokesSolver<dim>::solve()
  {
    return parameters.direct ? solve_directly() : solve_iteratively();
  }
} // namespace topofem
