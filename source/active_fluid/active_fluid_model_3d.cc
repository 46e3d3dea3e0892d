#include "active_fluid_model.templates.h"

namespace topofem
{
  template <>
  std::unique_ptr<Model>
  create_active_fluid_model<3>()
  {
    return std::make_unique<ActiveFluidModel<3>>();
  }
} // namespace topofem
