// Set-up costs of the Stokes matrices (2D Q2/Q1 on a uniform box, serial), in CPU
// seconds per phase, for four ways to build the system matrix and the
// preconditioner matrix (pressure mass + velocity component blocks):
//   1  two DynamicSparsityPattern passes, matrices from them (what TopoFEM does)
//   2  Trilinos sparsity patterns filled directly, matrices from them
//   3  DynamicSparsityPattern -> deal.II BlockSparsityPattern -> matrices
//   4  one pass with the pressure block; the preconditioner pattern filtered from it
// Usage: stokes_setup_costs REFINEMENT VARIANT (7 = 148,739 DoFs). Results and the
// conclusion in doc/performance.md ("Set-up of small 2D problems").
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>
#include <iostream>
using namespace dealii;
int main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const int dim = 2;
  MPI_Comm comm = MPI_COMM_WORLD;
  parallel::distributed::Triangulation<dim> tria(comm);
  GridGenerator::hyper_cube(tria, -1, 1);
  tria.refine_global(argc > 1 ? atoi(argv[1]) : 7);
  FESystem<dim> fe(FE_Q<dim>(2), dim, FE_Q<dim>(1), 1);
  DoFHandler<dim> dh(tria);
  Timer t;
  auto lap = [&](const char *w) { std::cout << w << " " << t.cpu_time() << "\n"; t.restart(); };
  dh.distribute_dofs(fe);
  std::vector<unsigned int> boc(dim + 1, 0); boc[dim] = 1;
  DoFRenumbering::component_wise(dh, boc);
  auto dpb = DoFTools::count_dofs_per_fe_block(dh, boc);
  IndexSet owned_all = dh.locally_owned_dofs();
  IndexSet rel_all = DoFTools::extract_locally_relevant_dofs(dh);
  std::vector<IndexSet> owned = {owned_all.get_view(0, dpb[0]), owned_all.get_view(dpb[0], dpb[0] + dpb[1])};
  std::vector<IndexSet> rel = {rel_all.get_view(0, dpb[0]), rel_all.get_view(dpb[0], dpb[0] + dpb[1])};
  lap("dofs");
  AffineConstraints<double> c(rel_all);
  DoFTools::make_hanging_node_constraints(dh, c);
  for (unsigned id = 0; id < 1; ++id)
    VectorTools::interpolate_boundary_values(dh, id, Functions::ZeroFunction<dim>(dim + 1), c, fe.component_mask(FEValuesExtractors::Vector(0)));
  c.close();
  lap("constraints");
  Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1), mc(dim + 1, dim + 1);
  for (unsigned a = 0; a < dim + 1; ++a)
    for (unsigned b = 0; b < dim + 1; ++b)
      {
        coupling[a][b] = (a == dim && b == dim) ? DoFTools::none : DoFTools::always;
        mc[a][b] = a == b ? DoFTools::always : DoFTools::none;
      }
  const int variant = argc > 2 ? atoi(argv[2]) : 0;
  if (variant == 0 || variant == 1) {
    TrilinosWrappers::BlockSparseMatrix A, M;
    BlockDynamicSparsityPattern dsp(rel);
    DoFTools::make_sparsity_pattern(dh, coupling, dsp, c, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned_all, comm, rel_all);
    lap("A dsp");
    A.reinit(owned, dsp, comm);
    lap("A reinit from dsp");
    BlockDynamicSparsityPattern mdsp(rel);
    DoFTools::make_sparsity_pattern(dh, mc, mdsp, c, false);
    SparsityTools::distribute_sparsity_pattern(mdsp, owned_all, comm, rel_all);
    lap("M dsp");
    M.reinit(owned, mdsp, comm);
    lap("M reinit from dsp");
  }
  lap("free");
  if (variant == 0 || variant == 2) {
    TrilinosWrappers::BlockSparseMatrix A, M;
    TrilinosWrappers::BlockSparsityPattern sp(owned, owned, rel, comm);
    DoFTools::make_sparsity_pattern(dh, coupling, sp, c, false, Utilities::MPI::this_mpi_process(comm));
    sp.compress();
    lap("B trilinos sp");
    A.reinit(sp);
    lap("B reinit from trilinos sp");
    TrilinosWrappers::BlockSparsityPattern msp(owned, owned, rel, comm);
    DoFTools::make_sparsity_pattern(dh, mc, msp, c, false, Utilities::MPI::this_mpi_process(comm));
    msp.compress();
    lap("B M trilinos sp");
    M.reinit(msp);
    lap("B M reinit");
  }
  lap("free");
  if (variant == 0 || variant == 3) {
    // C: DSP, then compressed deal.II BlockSparsityPattern
    BlockDynamicSparsityPattern dsp(rel);
    DoFTools::make_sparsity_pattern(dh, coupling, dsp, c, false);
    lap("C dsp");
    BlockSparsityPattern bsp; bsp.copy_from(dsp);
    lap("C copy to BSP");
    TrilinosWrappers::BlockSparseMatrix A;
    A.reinit(owned, bsp, comm);
    lap("C reinit from BSP");
    BlockDynamicSparsityPattern mdsp(rel);
    DoFTools::make_sparsity_pattern(dh, mc, mdsp, c, false);
    BlockSparsityPattern mbsp; mbsp.copy_from(mdsp);
    TrilinosWrappers::BlockSparseMatrix M;
    M.reinit(owned, mbsp, comm);
    lap("C M all");
  }
  if (variant == 4) {
    Table<2, DoFTools::Coupling> cpp(dim + 1, dim + 1);
    for (unsigned a = 0; a < dim + 1; ++a) for (unsigned b = 0; b < dim + 1; ++b) cpp[a][b] = DoFTools::always;
    BlockDynamicSparsityPattern dsp(rel);
    DoFTools::make_sparsity_pattern(dh, cpp, dsp, c, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned_all, comm, rel_all);
    lap("D dsp");
    BlockDynamicSparsityPattern mdsp(rel);
    std::vector<types::global_dof_index> re;
    std::vector<unsigned char> comp(rel[0].n_elements());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dh.active_cell_iterators()) if (!cell->is_artificial()) { cell->get_dof_indices(dofs);
      for (unsigned k = 0; k < dofs.size(); ++k) { unsigned cc = fe.system_to_component_index(k).first; if (cc < dim) comp[rel[0].index_within_set(dofs[k])] = cc; } }
    auto copy_rows = [&](const DynamicSparsityPattern &from, DynamicSparsityPattern &to, const IndexSet &rows, const auto &keep) {
      for (const auto row : rows) { re.clear();
        for (types::global_dof_index k = 0; k < from.row_length(row); ++k) if (keep(row, from.column_number(row, k))) re.push_back(from.column_number(row, k));
        to.add_entries(row, re.begin(), re.end(), true); } };
    copy_rows(dsp.block(1,1), mdsp.block(1,1), owned[1], [](auto, auto){return true;});
    copy_rows(dsp.block(0,0), mdsp.block(0,0), owned[0], [&](auto i, auto j){return comp[rel[0].index_within_set(i)] == comp[rel[0].index_within_set(j)];});
    lap("D filter");
    TrilinosWrappers::BlockSparseMatrix A, M;
    M.reinit(owned, mdsp, comm);
    lap("D M reinit");
    dsp.block(1,1).reinit(dpb[1], dpb[1], rel[1]); dsp.collect_sizes();
    A.reinit(owned, dsp, comm);
    lap("D A reinit");
  }
  std::cout << "dofs " << dh.n_dofs() << "\n";
}
