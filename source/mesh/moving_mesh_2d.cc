#include "moving_mesh.templates.h"

namespace topofem
{
  template class MovingMesh<2>;
} // namespace topofem
