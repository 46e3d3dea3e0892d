#include "active_fluid_model.templates.h"

namespace topofem
{
  template <>
  std::unique_ptr<Model>
  create_active_fluid_model<2>()
  {
    return std::make_unique<ActiveFluidModel<2>>();
  }
} // namespace topofem
