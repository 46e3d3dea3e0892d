#pragma once
// The parameters of an upper-convected Maxwell stress (a viscoelastic gel), declared and read
// in a model's Physics subsection by every model that offers one.
#include <deal.II/base/parameter_handler.h>

#include <string>

namespace topofem
{
  struct MaxwellParameters
  {
    double      viscosity = 0, relaxation_time = 1; // eta_p, tau
    std::string initial_stress;                     // expressions, parsed by MaxwellStress
    bool
    enabled() const
    {
      return viscosity > 0;
    }
  };

  // 'Polymer viscosity', 'Relaxation time', 'Initial polymer stress' in the current subsection.
  void
  declare_maxwell_parameters(dealii::ParameterHandler &prm);

  // Reads them from the current subsection; `physics_section` ("Model/Physics/") names them in
  // errors. A positive viscosity needs a positive relaxation time; an initial stress needs a gel.
  MaxwellParameters
  parse_maxwell_parameters(dealii::ParameterHandler &prm, const std::string &physics_section);
} // namespace topofem
