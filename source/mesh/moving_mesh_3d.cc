#include "moving_mesh.templates.h"

namespace topofem
{
  template class MovingMesh<3>;
} // namespace topofem
