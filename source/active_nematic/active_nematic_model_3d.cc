#include "active_nematic_model.templates.h"

namespace topofem
{
  template <>
  std::unique_ptr<Model>
  create_active_nematic_model<3>()
  {
    return std::make_unique<ActiveNematicModel<3>>();
  }
} // namespace topofem
