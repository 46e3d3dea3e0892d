#pragma once
#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <topofem/fem/dof_numbering.h>
#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/mesh/moving_mesh.h>

#include <cmath>

namespace topofem
{
  template <int dim>
  MovingMesh<dim>::MovingMesh(const dealii::parallel::distributed::Triangulation<dim> &triangulation,
                              const dealii::Mapping<dim>                              &reference_mapping,
                              const unsigned int                                       degree,
                              const MovingMeshParameters                              &parameters)
    : triangulation(triangulation)
    , reference_mapping(reference_mapping)
    , parameters(parameters)
    , fe(dealii::FE_Q<dim>(degree), dim)
    , dof_handler(triangulation)
  {
    const std::string where = parameters.section + "/Moving mesh/";
    prescribed_displacement = parse_expression<dim>(where + "Boundary displacement",
                                                    first_components(parameters.boundary_displacement, dim), dim);
    initial_displacement    = parse_expression<dim>(where + "Initial displacement",
                                                 first_components(parameters.initial_displacement, dim), dim);
  }

  template <int dim>
  MovingMesh<dim>::~MovingMesh() = default;

  template <int dim>
  void
  MovingMesh<dim>::distribute()
  {
    using namespace dealii;
    distribute_dofs_in_mesh_order(dof_handler, fe);
    owned    = dof_handler.locally_owned_dofs();
    relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
    const MPI_Comm communicator = triangulation.get_communicator();
    ghosted_displacement.reinit(owned, relevant, communicator);
    ghosted_velocity.reinit(owned, relevant, communicator);
    shift.reinit(owned, relevant, communicator);
    curvature.reinit(owned, communicator);
    free_surface_velocity.clear();
    hanging.clear();
    hanging.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, hanging);
    hanging.close();
    extension_preconditioner.reset(); // the extension operator lives on this mesh
    {
      const Quadrature<dim> support(fe.get_unit_support_points());
      FEValues<dim>         curved(reference_mapping, fe, support, update_quadrature_points);
      FEValues<dim>         straight(StaticMappingQ1<dim>::mapping, fe, support, update_quadrature_points);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            curved.reinit(cell);
            straight.reinit(cell);
            cell->get_dof_indices(dofs);
            for (unsigned int k = 0; k < dofs.size(); ++k)
              if (owned.is_element(dofs[k]))
                {
                  const unsigned int c = fe.system_to_component_index(k).first;
                  curvature[dofs[k]]   = curved.quadrature_point(k)[c] - straight.quadrature_point(k)[c];
                }
          }
      curvature.compress(VectorOperation::insert);
      hanging.distribute(curvature);
    }
    if (!eulerian) // it keeps referring to dof_handler and shift across mesh changes
      eulerian = std::make_unique<MappingQEulerian<dim, Vector>>(fe.degree, dof_handler, shift);
  }

  template <int dim>
  void
  MovingMesh<dim>::prepare_for_refinement()
  {
    transfer = std::make_unique<dealii::parallel::distributed::SolutionTransfer<dim, Vector>>(dof_handler);
    transfer->prepare_for_coarsening_and_refinement(ghosted_displacement);
  }

  template <int dim>
  void
  MovingMesh<dim>::finish_refinement()
  {
    distribute();
    Vector displacement(owned, triangulation.get_communicator());
    transfer->interpolate(displacement);
    transfer.reset();
    set_displacement(displacement);
  }

  template <int dim>
  void
  MovingMesh<dim>::prepare_for_serialization()
  {
    transfer = std::make_unique<dealii::parallel::distributed::SolutionTransfer<dim, Vector>>(dof_handler);
    transfer->prepare_for_serialization(ghosted_displacement);
  }

  template <int dim>
  void
  MovingMesh<dim>::deserialize()
  {
    distribute();
    transfer = std::make_unique<dealii::parallel::distributed::SolutionTransfer<dim, Vector>>(dof_handler);
    Vector displacement(owned, triangulation.get_communicator());
    transfer->deserialize(displacement);
    transfer.reset();
    set_displacement(displacement);
  }

  template <int dim>
  void
  MovingMesh<dim>::set_displacement(Vector &displacement)
  {
    hanging.distribute(displacement);
    ghosted_displacement = displacement;
    update_shift();
  }

  template <int dim>
  void
  MovingMesh<dim>::update_shift()
  {
    Vector owned_shift(owned, triangulation.get_communicator());
    owned_shift = ghosted_displacement;
    owned_shift += curvature;
    shift = owned_shift;
  }

  template <int dim>
  void
  MovingMesh<dim>::setup(const double time)
  {
    using namespace dealii;
    distribute();
    prescribed_displacement->set_time(time);
    move_to(boundary_values([&](auto, const Point<dim> &X, auto, const unsigned int c) {
                              return prescribed_displacement->value(X, c);
                            },
                            [&](auto, const Point<dim> &X, auto, const unsigned int c) {
                              return initial_displacement->value(X, c);
                            }));
  }

  template <int dim>
  void
  MovingMesh<dim>::move_to(const std::map<dealii::types::global_dof_index, std::pair<int, double>> &values)
  {
    std::map<dealii::types::global_dof_index, double> plain;
    for (const auto &[g, entry] : values)
      plain[g] = entry.second;
    extend(plain, ghosted_displacement);
    update_shift();
  }

  template <int dim>
  void
  MovingMesh<dim>::compute_velocity(const double t, const dealii::DoFHandler<dim> &fluid_dofs,
                                    const BlockVector &fluid_solution, const bool inside)
  {
    // d_t d of the prescribed expression by central differences (step 1e-6 (1 + |t|):
    // truncation ~1e-12, round-off ~1e-10 relative).
    const double delta = 1e-6 * (1 + std::abs(t));
    auto         rate  = [&](auto, const dealii::Point<dim> &X, auto, const unsigned int c) {
      prescribed_displacement->set_time(t + delta);
      const double ahead = prescribed_displacement->value(X, c);
      prescribed_displacement->set_time(t - delta);
      return (ahead - prescribed_displacement->value(X, c)) / (2 * delta);
    };
    const auto values = boundary_values(
      rate, [&](auto, auto, const unsigned int k, const unsigned int c) { return fluid_at_support_points[k][c]; },
      &fluid_dofs, &fluid_solution);
    free_surface_velocity.clear();
    std::map<dealii::types::global_dof_index, double> plain;
    for (const auto &[g, entry] : values)
      {
        plain[g] = entry.second;
        if (entry.first == 1)
          free_surface_velocity[g] = entry.second;
      }
    if (inside)
      extend(plain, ghosted_velocity);
  }

  template <int dim>
  void
  MovingMesh<dim>::advance(const double t, const double dt)
  {
    prescribed_displacement->set_time(t + dt);
    move_to(boundary_values([&](auto, const dealii::Point<dim> &X, auto, const unsigned int c) {
                              return prescribed_displacement->value(X, c);
                            },
                            [&](const dealii::types::global_dof_index g, auto, auto, auto) {
                              const auto it = free_surface_velocity.find(g);
                              return ghosted_displacement[g] + (it == free_surface_velocity.end() ? 0.0 : dt * it->second);
                            }));
  }

  template <int dim>
  std::map<dealii::types::global_dof_index, std::pair<int, double>>
  MovingMesh<dim>::boundary_values(const Rule &prescribed_rule, const Rule &free_rule,
                                   const dealii::DoFHandler<dim> *fluid_dofs, const BlockVector *fluid_solution) const
  {
    using namespace dealii;
    std::map<types::global_dof_index, std::pair<int, double>> values;
    // The displacement's support points: reference positions and, with a
    // fluid, its velocity there.
    const Quadrature<dim> support(fe.get_unit_support_points());
    FEValues<dim>         reference_values(reference_mapping, fe, support, update_quadrature_points);
    std::unique_ptr<FEValues<dim>> fluid_values;
    if (fluid_dofs)
      fluid_values = std::make_unique<FEValues<dim>>(*eulerian, fluid_dofs->get_fe(), support, update_values);
    fluid_at_support_points.assign(support.size(),
                                   dealii::Vector<double>(fluid_dofs ? fluid_dofs->get_fe().n_components() : 1));
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial() && cell->at_boundary())
        {
          bool values_ready = false;
          cell->get_dof_indices(dofs);
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const types::boundary_id id   = cell->face(f)->boundary_id();
                const int kind = parameters.prescribed.count(id) ? 2 : parameters.free_surfaces.count(id) ? 1 : 0;
                if (!values_ready)
                  {
                    reference_values.reinit(cell);
                    if (fluid_values)
                      {
                        const typename DoFHandler<dim>::active_cell_iterator fluid_cell(&triangulation, cell->level(),
                                                                                        cell->index(), fluid_dofs);
                        fluid_values->reinit(fluid_cell);
                        fluid_values->get_function_values(*fluid_solution, fluid_at_support_points);
                      }
                    values_ready = true;
                  }
                for (unsigned int i = 0; i < fe.n_dofs_per_face(f); ++i)
                  {
                    const unsigned int            k  = fe.face_to_cell_index(i, f);
                    const unsigned int            c  = fe.system_to_component_index(k).first;
                    const types::global_dof_index g  = dofs[k];
                    const auto                    it = values.find(g);
                    if (it != values.end() && it->second.first >= kind)
                      continue;
                    const Point<dim> &X = reference_values.quadrature_point(k);
                    values[g] = {kind, kind == 2 ? prescribed_rule(g, X, k, c) : kind == 1 ? free_rule(g, X, k, c) : 0.0};
                  }
              }
        }
    return values;
  }

  template <int dim>
  void
  MovingMesh<dim>::extend(const std::map<dealii::types::global_dof_index, double> &values, Vector &result)
  {
    using namespace dealii;
    const MPI_Comm            communicator = triangulation.get_communicator();
    // Every boundary DoF is constrained (to its kind's value), so the set of
    // constrained DoFs, and with it the operator and its AMG, is the same at
    // every call on a mesh: they are built once per mesh; only the lifted
    // right-hand side changes.
    AffineConstraints<double> constraints(relevant);
    constraints.merge(hanging);
    for (const auto &[g, value] : values)
      if (relevant.is_element(g) && !constraints.is_constrained(g))
        {
          constraints.add_line(g);
          constraints.set_inhomogeneity(g, value);
        }
    constraints.close();

    const bool new_operator = !extension_preconditioner;
    if (new_operator)
      {
        DynamicSparsityPattern pattern(relevant);
        DoFTools::make_sparsity_pattern(dof_handler, pattern, constraints, false);
        SparsityTools::distribute_sparsity_pattern(pattern, owned, communicator, relevant);
        extension_matrix.reinit(owned, owned, pattern, communicator);
      }
    Vector rhs(owned, communicator), solution(owned, communicator);

    // Component-wise Laplace (or linear elasticity, mu = lambda = 1) on the reference mesh.
    const QGauss<dim>  quadrature(fe.degree + 1);
    FEValues<dim>      values_on_cell(reference_mapping, fe, quadrature, update_gradients | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    const bool                       elastic = parameters.linear_elastic_extension;
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> cell_matrix(n, n);
    dealii::Vector<double> cell_rhs(n);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values_on_cell.reinit(cell);
          cell_matrix = 0;
          cell_rhs    = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j < n; ++j)
                if (elastic)
                  cell_matrix(i, j) += (2 * values_on_cell[displacement].symmetric_gradient(i, q) *
                                          values_on_cell[displacement].symmetric_gradient(j, q) +
                                        values_on_cell[displacement].divergence(i, q) *
                                          values_on_cell[displacement].divergence(j, q)) *
                                       values_on_cell.JxW(q);
                else if (fe.system_to_component_index(i).first == fe.system_to_component_index(j).first)
                  cell_matrix(i, j) +=
                    values_on_cell.shape_grad(i, q) * values_on_cell.shape_grad(j, q) * values_on_cell.JxW(q);
          cell->get_dof_indices(dofs);
          if (new_operator)
            constraints.distribute_local_to_global(cell_matrix, dofs, extension_matrix);
          constraints.distribute_local_to_global(cell_rhs, dofs, rhs, cell_matrix); // lifts the boundary values
        }
    rhs.compress(VectorOperation::add);
    if (new_operator)
      {
        extension_matrix.compress(VectorOperation::add);
        TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
        amg_data.elliptic              = true;
        amg_data.higher_order_elements = fe.degree > 1;
        std::vector<std::vector<bool>> constant_modes;
        DoFTools::extract_constant_modes(dof_handler, ComponentMask(), constant_modes);
        amg_data.constant_modes = constant_modes;
        extension_preconditioner = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        extension_preconditioner->initialize(extension_matrix, amg_data);
      }
    SolverControl    control(1000, 1e-12 * rhs.l2_norm() + 1e-300);
    SolverCG<Vector> cg(control);
    cg.solve(extension_matrix, solution, rhs, *extension_preconditioner);
    constraints.distribute(solution);
    result = solution;
  }

  template <int dim>
  typename MovingMesh<dim>::Quality
  MovingMesh<dim>::quality() const
  {
    using namespace dealii;
    Quality            q;
    const QGauss<dim>  quadrature(fe.degree + 1);
    FEValues<dim>      current(*eulerian, fe, quadrature, update_JxW_values | update_jacobians);
    FEValues<dim>      reference(reference_mapping, fe, quadrature, update_JxW_values | update_inverse_jacobians);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          current.reinit(cell);
          reference.reinit(cell);
          for (unsigned int k = 0; k < quadrature.size(); ++k)
            {
              q.minimum_jacobian_ratio = std::min(q.minimum_jacobian_ratio, current.JxW(k) / reference.JxW(k));
              // The deformation F = J_current J_reference^-1 from the reference
              // cell; its condition number sigma_max / sigma_min.
              const Tensor<2, dim> F = Tensor<2, dim>(current.jacobian(k)) * Tensor<2, dim>(reference.inverse_jacobian(k));
              const auto           s = eigenvalues(SymmetricTensor<2, dim>(symmetrize(transpose(F) * F)));
              if (s[dim - 1] > 0)
                q.maximum_distortion = std::max(q.maximum_distortion, std::sqrt(s[0] / s[dim - 1]));
              q.volume += current.JxW(k);
            }
        }
    const MPI_Comm communicator = triangulation.get_communicator();
    q.minimum_jacobian_ratio    = Utilities::MPI::min(q.minimum_jacobian_ratio, communicator);
    q.maximum_distortion        = Utilities::MPI::max(q.maximum_distortion, communicator);
    q.volume                    = Utilities::MPI::sum(q.volume, communicator);
    return q;
  }

  template <int dim>
  std::pair<double, double>
  MovingMesh<dim>::surface_mode(const unsigned int n) const
  {
    using namespace dealii;
    // Integrals over the free surfaces in the angle measure about the origin:
    // dtheta = (x . n) ds / r^2 in 2D, dOmega = (x . n) dS / r^3 in 3D.
    double                a = 0, b = 0;
    const QGauss<dim - 1> quadrature(fe.degree + 2);
    FEFaceValues<dim> face(*eulerian, fe, quadrature, update_quadrature_points | update_normal_vectors | update_JxW_values);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && parameters.free_surfaces.count(cell->face(f)->boundary_id()))
            {
              face.reinit(cell, f);
              for (unsigned int k = 0; k < quadrature.size(); ++k)
                {
                  const Point<dim> &x       = face.quadrature_point(k);
                  const double      r       = x.norm();
                  const double      measure = (x * face.normal_vector(k)) / std::pow(r, dim) * face.JxW(k);
                  if constexpr (dim == 2)
                    {
                      const double theta = std::atan2(x[1], x[0]);
                      a += r * std::cos(n * theta) * measure;
                      b += r * std::sin(n * theta) * measure;
                    }
                  else // axisymmetric about z
                    a += r * std::legendre(n, x[dim - 1] / r) * measure;
                }
            }
    const MPI_Comm communicator = triangulation.get_communicator();
    // Projections onto cos(n theta) (norm pi, 2 pi for n = 0) or P_n (norm 4 pi/(2n + 1)).
    const double factor = dim == 2 ? (n == 0 ? 0.5 / M_PI : 1 / M_PI) : (2 * n + 1) / (4 * M_PI);
    return {factor * Utilities::MPI::sum(a, communicator), factor * Utilities::MPI::sum(b, communicator)};
  }
} // namespace topofem
