#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>

#include <topofem/fem/field_constraints.h>

namespace topofem
{
  using namespace dealii;

  template <int dim>
  void
  make_field_constraints(const DoFHandler<dim> &dof_handler, const std::vector<PeriodicPair> &periodic_pairs,
                         const std::set<types::boundary_id> &anchored_boundaries,
                         AffineConstraints<double> &field_constraints, AffineConstraints<double> &increment_constraints)
  {
    const IndexSet relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
    field_constraints.clear();
    field_constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, field_constraints);
    for (const PeriodicPair &pair : periodic_pairs)
      DoFTools::make_periodicity_constraints(dof_handler, pair.boundary_1, pair.boundary_2, pair.direction,
                                             field_constraints);
    field_constraints.close();

    increment_constraints.clear();
    increment_constraints.reinit(relevant);
    increment_constraints.merge(field_constraints);
    if (!anchored_boundaries.empty())
      {
        AffineConstraints<double> dirichlet(relevant);
        for (const types::boundary_id id : anchored_boundaries)
          DoFTools::make_zero_boundary_constraints(dof_handler, id, dirichlet);
        dirichlet.close();
        increment_constraints.merge(dirichlet, AffineConstraints<double>::left_object_wins);
      }
    increment_constraints.close();
  }

  template <int dim>
  void
  reinit_field_matrix(TrilinosWrappers::SparseMatrix &matrix, const DoFHandler<dim> &dof_handler,
                      const AffineConstraints<double> &constraints, const MPI_Comm communicator)
  {
    const IndexSet         owned    = dof_handler.locally_owned_dofs();
    const IndexSet         relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned, communicator, relevant);
    matrix.reinit(owned, owned, dsp, communicator);
  }

  template void
  make_field_constraints(const DoFHandler<2> &, const std::vector<PeriodicPair> &, const std::set<types::boundary_id> &,
                         AffineConstraints<double> &, AffineConstraints<double> &);
  template void
  make_field_constraints(const DoFHandler<3> &, const std::vector<PeriodicPair> &, const std::set<types::boundary_id> &,
                         AffineConstraints<double> &, AffineConstraints<double> &);
  template void
  reinit_field_matrix(TrilinosWrappers::SparseMatrix &, const DoFHandler<2> &, const AffineConstraints<double> &, MPI_Comm);
  template void
  reinit_field_matrix(TrilinosWrappers::SparseMatrix &, const DoFHandler<3> &, const AffineConstraints<double> &, MPI_Comm);
} // namespace topofem
