#pragma once
// Constraints and matrices shared by the order-parameter fields of the fluid
// models (polarity, Q tensor): hanging nodes and periodicity for the field
// itself, plus zero increments on strongly anchored boundaries for its time
// steps; Trilinos matrices with the sparsity of a set of constraints.
#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <topofem/mesh/mesh.h>

#include <set>
#include <vector>

namespace topofem
{
  template <int dim>
  void
  make_field_constraints(const dealii::DoFHandler<dim>               &dof_handler,
                         const std::vector<PeriodicPair>             &periodic_pairs,
                         const std::set<dealii::types::boundary_id>  &anchored_boundaries,
                         dealii::AffineConstraints<double>           &field_constraints,
                         dealii::AffineConstraints<double>           &increment_constraints);

  template <int dim>
  void
  reinit_field_matrix(dealii::TrilinosWrappers::SparseMatrix  &matrix,
                      const dealii::DoFHandler<dim>           &dof_handler,
                      const dealii::AffineConstraints<double> &constraints,
                      MPI_Comm                                 communicator);
} // namespace topofem
