#include "stokes_solver.templates.h"

namespace topofem
{
  template class StokesSolver<2>;
} // namespace topofem
