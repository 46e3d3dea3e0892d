#include "stokes_solver.templates.h"

namespace topofem
{
  template class StokesSolver<3>;
} // namespace topofem
