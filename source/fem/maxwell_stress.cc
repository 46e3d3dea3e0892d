#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/fem/maxwell_stress.h>
#include <topofem/fem/expression.h>
#include <topofem/fem/field_constraints.h>

#include <cmath>

namespace topofem
{
  using namespace dealii;

  namespace
  {
    // The symmetric tensor of the unrolled components (xx, yy, (zz,) xy, (xz, yz)).
    template <int dim, typename Values>
    Tensor<2, dim>
    symmetric_tensor_of(const Values &values)
    {
      Tensor<2, dim> T;
      for (unsigned int u = 0; u < MaxwellStress<dim>::n_components; ++u)
        {
          const auto ij   = SymmetricTensor<2, dim>::unrolled_to_component_indices(u);
          T[ij[0]][ij[1]] = T[ij[1]][ij[0]] = values[u];
        }
      return T;
    }
  } // namespace

  template <int dim>
  MaxwellStress<dim>::MaxwellStress(const parallel::distributed::Triangulation<dim> &triangulation,
                                    const Mapping<dim> &mapping, const unsigned int degree,
                                    const unsigned int quadrature_degree, const std::vector<PeriodicPair> &periodic_pairs,
                                    const double viscosity, const double relaxation_time, const std::string &entry,
                                    const std::string &initial_text)
    : mapping(mapping)
    , periodic_pairs(periodic_pairs)
    , quadrature_degree(quadrature_degree)
    , eta_p(viscosity)
    , tau(relaxation_time)
    , fe(FE_Q<dim>(degree), n_components)
    , dof_handler(triangulation)
  {
    if (!initial_text.empty())
      initial = parse_expression<dim>(entry, initial_text, n_components);
  }

  template <int dim>
  void
  MaxwellStress<dim>::setup(const MPI_Comm comm)
  {
    setup_space(comm);
    if (initial)
      {
        VectorTools::interpolate(mapping, dof_handler, *initial, state);
        constraints.distribute(state);
      }
    ghosted       = state;
    explicit_part = ghosted;
  }


  template <int dim>
  void
  MaxwellStress<dim>::setup_space(const MPI_Comm comm)
  {
    communicator = comm;
    dof_handler.distribute_dofs(fe);
    owned    = dof_handler.locally_owned_dofs();
    relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
    make_field_constraints(dof_handler, periodic_pairs, {}, constraints, unused);
    reinit_field_matrix(mass, dof_handler, constraints, communicator);
    const QGauss<dim>  quadrature(quadrature_degree);
    FEValues<dim>      values(mapping, fe, quadrature, update_values | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> cell_mass(n, n);
    std::vector<types::global_dof_index> dofs(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          cell_mass = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j < n; ++j)
                if (fe.system_to_component_index(i).first == fe.system_to_component_index(j).first)
                  cell_mass(i, j) += values.shape_value(i, q) * values.shape_value(j, q) * values.JxW(q);
          cell->get_dof_indices(dofs);
          constraints.distribute_local_to_global(cell_mass, dofs, mass);
        }
    mass.compress(VectorOperation::add);
    mass_preconditioner = std::make_unique<TrilinosWrappers::PreconditionJacobi>();
    mass_preconditioner->initialize(mass);
    for (Vector *v : {&state, &state_1, &state_2, &state_3})
      v->reinit(owned, communicator);
    ghosted.reinit(owned, relevant, communicator);
    explicit_part.reinit(owned, relevant, communicator);
    b = 0;
  }


  template <int dim>
  void
  MaxwellStress<dim>::prepare_for_refinement()
  {
    refinement_states.clear();
    std::vector<const Vector *> sources;
    for (const Vector *v : {&state, &state_1, &state_2})
      {
        refinement_states.emplace_back(owned, relevant, communicator);
        refinement_states.back() = *v;
      }
    for (const Vector &v : refinement_states)
      sources.push_back(&v);
    transfer = std::make_unique<parallel::distributed::SolutionTransfer<dim, Vector>>(dof_handler);
    transfer->prepare_for_coarsening_and_refinement(sources);
  }


  template <int dim>
  void
  MaxwellStress<dim>::interpolate_after_refinement()
  {
    setup_space(communicator);
    std::vector<Vector *> targets{&state, &state_1, &state_2};
    transfer->interpolate(targets);
    for (Vector *v : targets)
      constraints.distribute(*v);
    transfer.reset();
    refinement_states.clear();
    ghosted       = state;
    explicit_part = ghosted;
  }

  template <int dim>
  void
  MaxwellStress<dim>::explicit_stress(const typename Triangulation<dim>::active_cell_iterator &tria_cell,
                                      std::vector<Tensor<2, dim>>                              &result) const
  {
    const QGauss<dim> quadrature(quadrature_degree);
    FEValues<dim>     values(mapping, fe, quadrature, update_values);
    const typename DoFHandler<dim>::active_cell_iterator cell(&dof_handler.get_triangulation(), tria_cell->level(),
                                                              tria_cell->index(), &dof_handler);
    values.reinit(cell);
    std::vector<dealii::Vector<double>> sigma(quadrature.size(), dealii::Vector<double>(n_components));
    values.get_function_values(explicit_part, sigma);
    for (unsigned int q = 0; q < quadrature.size(); ++q)
      result[q] = symmetric_tensor_of<dim>(sigma[q]);
  }


  template <int dim>
  typename MaxwellStress<dim>::Moments
  MaxwellStress<dim>::assemble_load(const DoFHandler<dim> &flow, const BlockVector &solution, Vector &load,
                                     const bool previous) const
  {
    Vector previous_ghosted;
    if (previous)
      {
        previous_ghosted.reinit(owned, relevant, communicator);
        previous_ghosted = state_1;
      }
    const Vector &stress = previous ? previous_ghosted : ghosted;
    const QGauss<dim> quadrature(quadrature_degree);
    FEValues<dim>     values(mapping, fe, quadrature, update_values | update_gradients | update_JxW_values);
    FEValues<dim>     flow_values(mapping, flow.get_fe(), quadrature, update_values | update_gradients);
    const FEValuesExtractors::Vector velocity(0);
    const unsigned int               n = fe.n_dofs_per_cell();
    dealii::Vector<double>           cell_load(n);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<dealii::Vector<double>>  sigma(quadrature.size(), dealii::Vector<double>(n_components));
    std::vector<std::vector<Tensor<1, dim>>> sigma_gradients(quadrature.size(), std::vector<Tensor<1, dim>>(n_components));
    std::vector<Tensor<1, dim>> v(quadrature.size());
    std::vector<Tensor<2, dim>> grad_v(quadrature.size());
    load.reinit(owned, communicator);
    Moments      moments;
    double       volume = 0, energy = 0, dissipation = 0;
    unsigned int defined = 1; // C positive definite at every point (its invariants all positive)
    const double modulus = eta_p / tau;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          const typename DoFHandler<dim>::active_cell_iterator flow_cell(&flow.get_triangulation(), cell->level(),
                                                                         cell->index(), &flow);
          flow_values.reinit(flow_cell);
          values.get_function_values(stress, sigma);
          values.get_function_gradients(stress, sigma_gradients);
          flow_values[velocity].get_function_values(solution, v);
          flow_values[velocity].get_function_gradients(solution, grad_v);
          cell_load = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Tensor<2, dim> Sigma = symmetric_tensor_of<dim>(sigma[q]);
              const Tensor<2, dim> &W    = grad_v[q];
              const Tensor<2, dim> rate  = W * Sigma + Sigma * transpose(W);
              for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int u  = fe.system_to_component_index(i).first;
                  const auto         ij = SymmetricTensor<2, dim>::unrolled_to_component_indices(u);
                  cell_load(i) += (rate[ij[0]][ij[1]] - v[q] * sigma_gradients[q][u]) * values.shape_value(i, q) *
                                  values.JxW(q);
                }
              const SymmetricTensor<2, dim> C = unit_symmetric_tensor<dim>() + symmetrize(Sigma) / modulus;
              const double                  det = determinant(C);
              if (det > 0 && trace(C) > 0 && (dim == 2 || second_invariant(C) > 0))
                {
                  energy += 0.5 * modulus * (trace(C) - dim - std::log(det)) * values.JxW(q);
                  dissipation += 0.5 * modulus / tau * (trace(C + invert(C)) - 2 * dim) * values.JxW(q);
                }
              else
                defined = 0;
              moments.mean_xy += Sigma[0][1] * values.JxW(q);
              moments.mean_normal_difference += (Sigma[0][0] - Sigma[1][1]) * values.JxW(q);
              volume += values.JxW(q);
            }
          cell->get_dof_indices(dofs);
          constraints.distribute_local_to_global(cell_load, dofs, load);
        }
    load.compress(VectorOperation::add);
    const double sums[5] = {moments.mean_xy, moments.mean_normal_difference, volume, energy, dissipation};
    double       total[5];
    Utilities::MPI::sum(ArrayView<const double>(sums, 5), communicator, ArrayView<double>(total, 5));
    return {total[0] / total[2], total[1] / total[2], explicit_power, total[3], total[4],
            Utilities::MPI::min(defined, communicator) == 1};
  }

  template <int dim>
  void
  MaxwellStress<dim>::Moments::add_to(Statistics &statistics) const
  {
    statistics.add("Mean polymer stress xy", mean_xy);
    statistics.add("Mean normal stress difference", mean_normal_difference);
    if (energy_defined)
      {
        statistics.add("Polymer elastic energy", elastic_energy);
        statistics.add("Polymer relaxation dissipation", relaxation_dissipation);
      }
  }


  template <int dim>
  typename MaxwellStress<dim>::Vector
  MaxwellStress<dim>::solve_mass(Vector &rhs) const
  {
    constraints.set_zero(rhs);
    Vector        x(owned, communicator);
    SolverControl control(1000, 1e-13 * rhs.l2_norm() + 1e-300);
    SolverCG<Vector> cg(control);
    cg.solve(mass, x, rhs, *mass_preconditioner);
    constraints.distribute(x);
    return x;
  }


  template <int dim>
  void
  MaxwellStress<dim>::prepare_step(const double alpha, const double beta, const double c, const double w,
                                   const double dt, const Vector &load_n, const Vector &load_1)
  {
    // M A = [M (beta Sigma^n - c Sigma^(n-1)) + dt ((1 + w) E^n - w E^(n-1))] / (alpha + dt/tau)
    Vector combination(state), rhs(owned, communicator);
    combination *= beta;
    if (c != 0)
      combination.add(-c, state_1);
    mass.vmult(rhs, combination);
    rhs.add(dt * (1 + w), load_n);
    if (w != 0)
      rhs.add(-dt * w, load_1);
    rhs *= 1 / (alpha + dt / tau);
    // Copied, not moved: a move would give explicit_part the owned layout of
    // the solution, and cells at a process boundary would read 0 for its ghosts.
    const Vector a = solve_mass(rhs);
    explicit_part  = a;
    b             = (dt / tau) / (alpha + dt / tau);
  }


  template <int dim>
  void
  MaxwellStress<dim>::complete_step(const DoFHandler<dim> &flow, const BlockVector &solution)
  {
    // (Sigma, phi) = (A + b 2 eta_p D(v), phi)
    const QGauss<dim> quadrature(quadrature_degree);
    FEValues<dim>     values(mapping, fe, quadrature, update_values | update_JxW_values);
    FEValues<dim>     flow_values(mapping, flow.get_fe(), quadrature, update_gradients);
    const unsigned int n = fe.n_dofs_per_cell();
    double             power = 0; // int A : grad v
    std::vector<Tensor<2, dim>> grad_v(quadrature.size());
    dealii::Vector<double>               cell_rhs(n);
    std::vector<types::global_dof_index> dofs(n);
    std::vector<dealii::Vector<double>>  a_values(quadrature.size(), dealii::Vector<double>(n_components));
    std::vector<SymmetricTensor<2, dim>> D(quadrature.size());
    Vector                               rhs(owned, communicator);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          const typename DoFHandler<dim>::active_cell_iterator flow_cell(&flow.get_triangulation(), cell->level(),
                                                                         cell->index(), &flow);
          flow_values.reinit(flow_cell);
          values.get_function_values(explicit_part, a_values);
          flow_values[FEValuesExtractors::Vector(0)].get_function_symmetric_gradients(solution, D);
          flow_values[FEValuesExtractors::Vector(0)].get_function_gradients(solution, grad_v);
          cell_rhs = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            power += scalar_product(symmetric_tensor_of<dim>(a_values[q]), grad_v[q]) * values.JxW(q);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              {
                const unsigned int u  = fe.system_to_component_index(i).first;
                const auto         ij = SymmetricTensor<2, dim>::unrolled_to_component_indices(u);
                cell_rhs(i) += (a_values[q][u] + 2 * b * eta_p * D[q][ij[0]][ij[1]]) * values.shape_value(i, q) *
                               values.JxW(q);
              }
          cell->get_dof_indices(dofs);
          constraints.distribute_local_to_global(cell_rhs, dofs, rhs);
        }
    rhs.compress(VectorOperation::add);
    explicit_power = Utilities::MPI::sum(power, communicator);
    state_3        = state_2;
    state_2        = state_1;
    state_1        = state;
    state          = solve_mass(rhs);
    ghosted       = state;
    explicit_part = state; // until the next step is prepared
    b             = 0;
  }


  template <int dim>
  double
  MaxwellStress<dim>::extrapolation_distance(const std::vector<double> &weights) const
  {
    Assert(weights.size() <= 3, ExcInternalError());
    const Vector *past[] = {&state_1, &state_2, &state_3};
    Vector        difference(state);
    for (unsigned int j = 0; j < weights.size(); ++j)
      difference.add(-weights[j], *past[j]);
    return difference.linfty_norm() * tau / eta_p;
  }


  template <int dim>
  void
  MaxwellStress<dim>::undo_step()
  {
    state         = state_1;
    state_1       = state_2;
    state_2       = state_3;
    ghosted       = state;
    explicit_part = ghosted;
    b             = 0;
  }


  template <int dim>
  std::unique_ptr<SerializedVectors<dim, typename MaxwellStress<dim>::Vector>>
  MaxwellStress<dim>::prepare_checkpoint() const
  {
    auto vectors = std::make_unique<SerializedVectors<dim, Vector>>(dof_handler);
    vectors->prepare({&state, &state_1, &state_2}, [&] { return Vector(owned, relevant, communicator); });
    return vectors;
  }


  template <int dim>
  void
  MaxwellStress<dim>::load_checkpoint(const MPI_Comm comm)
  {
    setup_space(comm);
    SerializedVectors<dim, Vector>(dof_handler).load({&state, &state_1, &state_2});
    // As after complete_step.
    ghosted       = state;
    explicit_part = ghosted;
    b             = 0;
  }


  template <int dim>
  void
  MaxwellStress<dim>::add_to_output(DataOut<dim> &data_out)
  {
    std::vector<std::string> names;
    const char               axis[] = "xyz";
    for (unsigned int u = 0; u < n_components; ++u)
      {
        const auto ij = SymmetricTensor<2, dim>::unrolled_to_component_indices(u);
        names.push_back(std::string("polymer_stress_") + axis[ij[0]] + axis[ij[1]]);
      }
    data_out.add_data_vector(dof_handler, ghosted, names);
  }

  template class MaxwellStress<2>;
  template class MaxwellStress<3>;
} // namespace topofem
