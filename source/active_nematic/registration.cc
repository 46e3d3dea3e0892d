#include <topofem/active_nematic/active_nematic_model.h>
#include <topofem/active_nematic/parameters.h>

TOPOFEM_REGISTER_MODEL(
  "active nematic",
  "Beris-Edwards Q-tensor hydrodynamics of an active or passive nematic (Landau-de Gennes bulk energy, "
  "one- or two-constant elasticity, co-rotation and flow alignment, active stress -zeta Q) on the "
  "Taylor-Hood Stokes core, advanced by a semi-implicit SBDF2 scheme.",
  [](unsigned int dim) {
    return dim == 2 ? topofem::create_active_nematic_model<2>() : topofem::create_active_nematic_model<3>();
  },
  &topofem::declare_active_nematic_parameters)
