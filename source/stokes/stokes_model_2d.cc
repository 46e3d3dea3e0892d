#include "stokes_model.templates.h"

namespace topofem
{
  template <>
  std::unique_ptr<Model>
  create_stokes_model<2>()
  {
    return std::make_unique<StokesModel<2>>();
  }
} // namespace topofem
