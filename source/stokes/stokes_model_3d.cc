#include "stokes_model.templates.h"

namespace topofem
{
  template <>
  std::unique_ptr<Model>
  create_stokes_model<3>()
  {
    return std::make_unique<StokesModel<3>>();
  }
} // namespace topofem
