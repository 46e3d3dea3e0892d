#pragma once
// `set Model = Stokes`: steady Stokes flow on a scene's mesh, solved in cycles of
// (global or adaptive) refinement. With an exact solution named in subsection
// "Stokes/Convergence study" every cycle's errors and observed rates go to the
// statistics, convergence.csv and two plots (error against DoFs and against
// wall time).
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/model.h>

namespace topofem
{
  void
  declare_stokes_parameters(dealii::ParameterHandler &prm);

  template <int dim>
  std::unique_ptr<Model>
  create_stokes_model();
} // namespace topofem
