#include <topofem/core/input_error.h>
#include <topofem/fem/maxwell_parameters.h>

namespace topofem
{
  using namespace dealii;

  void
  declare_maxwell_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Polymer viscosity", "0", Patterns::Double(0),
                      "Viscoelastic gel: viscosity eta_p of an upper-convected Maxwell stress Sigma, "
                      "tau (d_t Sigma + (v.grad) Sigma - grad v Sigma - Sigma grad v^T) + Sigma = 2 eta_p D, "
                      "added to the stress; the solvent keeps 'eta'. 0: a viscous fluid (nothing built). "
                      "tau -> 0 recovers the viscous fluid of viscosity eta + eta_p.");
    prm.declare_entry("Relaxation time", "1", Patterns::Double(0), "Maxwell relaxation time tau (> 0).");
    prm.declare_entry("Initial polymer stress", "", Patterns::Anything(),
                      "If not empty: Sigma at t = 0 as expressions in x, y, (z) of its components xx; yy; "
                      "xy (2D) or xx; yy; zz; xy; xz; yz (3D); empty: Sigma = 0.");
  }


  MaxwellParameters
  parse_maxwell_parameters(ParameterHandler &prm, const std::string &physics_section)
  {
    MaxwellParameters p;
    p.viscosity       = prm.get_double("Polymer viscosity");
    p.relaxation_time = prm.get_double("Relaxation time");
    p.initial_stress  = prm.get("Initial polymer stress");
    if (p.enabled() && !(p.relaxation_time > 0))
      throw InputError(physics_section + "Relaxation time", "must be positive for a viscoelastic gel");
    if (!p.enabled() && !p.initial_stress.empty())
      throw InputError(physics_section + "Initial polymer stress", "needs 'Polymer viscosity' > 0");
    return p;
  }
} // namespace topofem
