#include <topofem/active_fluid/active_fluid_model.h>
#include <topofem/active_fluid/parameters.h>

TOPOFEM_REGISTER_MODEL(
  "active fluid",
  "the active polar fluid (physics.md §1): Stokes flow coupled to a unit polarity field with Frank "
  "elasticity, flow alignment and activity, advanced in time by an adaptive IMEX or explicit scheme.",
  [](unsigned int dim) {
    return dim == 2 ? topofem::create_active_fluid_model<2>() : topofem::create_active_fluid_model<3>();
  },
  &topofem::declare_active_fluid_parameters)
