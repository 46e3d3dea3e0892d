// verification.md §D: gradient descent decreases the energy monotonically and
// the relaxed shape does not depend on the step size nor on the relaxer
// (gradient descent with two initial steps, FIRE, L-BFGS, overdamped and
// Kelvin-Voigt dynamics).
#include "dome_common.h"
#include "model_driver.h"
#include "test_tools.h"

using namespace lattice_test;

namespace
{
  Relaxed
  dome(const std::string &relaxer_settings, const std::string &label)
  {
    return relax(dome_scene("0.2", "1e-8", "set Maximum iterations = 300000\n" + relaxer_settings), label);
  }
} // namespace

int
main()
{
  const Relaxed reference = dome("set Method = lbfgs", "L-BFGS");
  check("L-BFGS converged", reference.result.converged);
  const std::vector<std::pair<std::string, std::string>> variants = {
    {"gradient descent, initial step 0.01",
     "set Method = gradient descent\nsubsection Gradient descent\nset Initial step = 0.01\nend"},
    {"gradient descent, initial step 1",
     "set Method = gradient descent\nsubsection Gradient descent\nset Initial step = 1\nend"},
    {"FIRE", "set Method = fire"},
    {"overdamped, dt = 0.05", "set Method = overdamped\nsubsection Overdamped\nset Time step = 0.05\nend"},
    {"Kelvin-Voigt, dt = 0.05, eta = 0.2",
     "set Method = kelvin-voigt\nsubsection Kelvin-Voigt\nset Time step = 0.05\nset Spring viscosity = 0.2\nend"},
  };
  for (const auto &[label, settings] : variants)
    {
      const Relaxed r = dome(settings, label);
      check(label + ": converged", r.result.converged);
      check_below(label + ": max node distance to the L-BFGS shape",
                  distance_after_alignment(r.x, reference.x), 1e-5);
      if (label.rfind("gradient descent", 0) == 0)
        {
          bool monotone = true;
          for (std::size_t k = 1; k < r.result.history.size(); ++k)
            monotone = monotone && r.result.history[k].energy <= r.result.history[k - 1].energy;
          check(label + ": energy decreases at every iteration (" +
                  std::to_string(r.result.history.size() - 1) + " iterations)",
                monotone);
        }
    }
  // L-BFGS too only accepts steps that lower the energy.
  bool monotone = true;
  for (std::size_t k = 1; k < reference.result.history.size(); ++k)
    monotone = monotone && reference.result.history[k].energy <= reference.result.history[k - 1].energy;
  check("L-BFGS: energy decreases at every iteration", monotone);

  // verification.md §E: an unreachable force tolerance ends in a clear stop
  // (round-off stagnation), well before the iteration cap, at the minimum.
  const Relaxed r = dome("set Method = lbfgs\nset Force tolerance = 1e-14", "L-BFGS, tolerance 1e-14");
  check("unreachable tolerance: stopped by stagnation (" + r.result.reason + ")",
        !r.result.converged && r.result.iterations < 300000 &&
          r.result.reason.find("round-off") != std::string::npos);
  check_below("unreachable tolerance: distance to the converged shape",
              distance_after_alignment(r.x, reference.x), 1e-5);
  return result();
}
