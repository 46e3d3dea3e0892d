#pragma once
// DoFs numbered in the Z order of the cells (DoFRenumbering::hierarchical), a
// numbering that depends on the mesh alone. deal.II's default follows the
// active-cell iterators, whose order within a level reflects the cell indices
// freed and reused by earlier coarsening, so the same mesh loaded from a
// checkpoint would be numbered differently than in the uninterrupted run (and
// its Stokes solves would take other iteration counts).
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/fe/fe.h>

namespace topofem
{
  template <int dim, int spacedim>
  void
  distribute_dofs_in_mesh_order(dealii::DoFHandler<dim, spacedim> &dof_handler,
                                const dealii::FiniteElement<dim, spacedim> &fe)
  {
    dof_handler.distribute_dofs(fe);
    dealii::DoFRenumbering::hierarchical(dof_handler);
  }
} // namespace topofem
