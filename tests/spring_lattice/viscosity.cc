// Viscous springs (issue 5):
//  - extrinsic viscosity (node friction gamma against the surroundings, the
//    `overdamped` relaxer): one spring of stiffness k between two free nodes
//    relaxes as l - l0 ~ exp(-2 k t / gamma); explicit Euler multiplies the
//    mismatch by exactly (1 - 2 k dt / gamma) per step.
//  - intrinsic viscosity by a dashpot eta per spring (Kelvin-Voigt): the
//    mismatch decays by (1 - 2 k dt / (gamma + 2 eta)) per step.
//  - intrinsic viscosity by rest-length remodelling (dl0/dt = (l - l0)/tau
//    between force-balanced stages): at fixed shape a stage multiplies every
//    mismatch l - l0 by (1 - f), f = 1 - exp(-dt/tau); so it scales the forces
//    of a force-balanced state by (1 - f) too: the state stays balanced and
//    E_{k+1} = (1 - f)^2 E_k exactly.
#include <topofem/spring_lattice/energy.h>
#include <topofem/spring_lattice/relaxer.h>

#include "model_driver.h"
#include "test_tools.h"

using namespace lattice_test;

int
main()
{
  {
    Lattice two;
    two.reference = {Vec3{{0., 0., 0.}}, Vec3{{1.5, 0., 0.}}};
    two.normal    = {Vec3{{0., 0., 1.}}, Vec3{{0., 0., 1.}}};
    two.layer     = {0, 0};
    two.arc_length = {0., 1.5};
    const double k = 2., gamma = 3., dt = 0.01, l0 = 1.;
    two.springs   = {{0, 1, SpringType::in_plane, k, l0}};
    dealii::ParameterHandler prm;
    RelaxerRegistry::declare_all_parameters(prm);
    prm.enter_subsection("Overdamped");
    prm.set("Time step", std::to_string(dt));
    prm.set("Friction coefficient", std::to_string(gamma));
    prm.leave_subsection();
    auto relaxer = RelaxerRegistry::create("overdamped");
    relaxer->parse_parameters(prm);
    StoppingRules rules;
    rules.force_tolerance = 0.;
    const unsigned steps  = 100;
    rules.max_iterations  = steps;
    std::vector<double> x = flatten(two.reference);
    SpringEnergy        energy(two, false);
    relaxer->minimize(energy, x, rules);
    const double l = std::abs(x[3] - x[0]);
    check_close("Euler: (l - l0) / (l(0) - l0) vs (1 - 2 k dt/gamma)^n", (l - l0) / 0.5,
                std::pow(1. - 2. * k * dt / gamma, steps), 1e-12);
    check_close("continuous: (l - l0) / (l(0) - l0) vs exp(-2 k t/gamma) (O(dt))", (l - l0) / 0.5,
                std::exp(-2. * k * dt * steps / gamma), 0.01);

    // With a dashpot eta on the spring (Kelvin-Voigt): rate 2k / (gamma + 2 eta).
    const double eta = 0.7;
    prm.enter_subsection("Kelvin-Voigt");
    prm.set("Time step", std::to_string(dt));
    prm.set("Friction coefficient", std::to_string(gamma));
    prm.set("Spring viscosity", std::to_string(eta));
    prm.leave_subsection();
    auto kv = RelaxerRegistry::create("kelvin-voigt");
    kv->parse_parameters(prm);
    std::vector<double> y = flatten(two.reference);
    kv->minimize(energy, y, rules);
    const double lk = std::abs(y[3] - y[0]);
    check_close("Kelvin-Voigt: (l - l0) / (l(0) - l0) vs (1 - 2 k dt/(gamma + 2 eta))^n", (lk - l0) / 0.5,
                std::pow(1. - 2. * k * dt / (gamma + 2. * eta), steps), 1e-10);
  }
  {
    // Remodelling a dome: rest lengths follow the current lengths.
    const double tau = 0.5, dt = 0.25, f = 1. - std::exp(-dt / tau);
    Relaxed      r = relax(dome_scene("0.2", "1e-9", ""), "dome before remodelling");
    dealii::ParameterHandler prm;
    RelaxerRegistry::declare_all_parameters(prm);
    auto relaxer = RelaxerRegistry::create("lbfgs");
    relaxer->parse_parameters(prm);
    StoppingRules rules;
    rules.force_tolerance = 1e-9;
    std::vector<double> x = flatten(r.x);
    double              e = r.result.energy;
    bool                bound_holds = true;
    for (unsigned stage = 1; stage <= 6; ++stage)
      {
        for (Spring &s : r.lattice.springs)
          {
            const double l = (Vec3{{x[3 * s.j], x[3 * s.j + 1], x[3 * s.j + 2]}} -
                              Vec3{{x[3 * s.i], x[3 * s.i + 1], x[3 * s.i + 2]}}).norm();
            s.rest_length += f * (l - s.rest_length);
          }
        SpringEnergy energy(r.lattice, true);
        const auto   res = relaxer->minimize(energy, x, rules);
        std::cout << "  stage " << stage << ": E = " << res.energy << ", (1 - f)^2 E_prev = "
                  << (1. - f) * (1. - f) * e << std::endl;
        bound_holds = bound_holds && std::abs(res.energy / ((1. - f) * (1. - f) * e) - 1.) < 1e-6;
        e           = res.energy;
      }
    check("remodelling: E_{k+1} = (1 - f)^2 E_k (1e-6) at every stage", bound_holds);
  }
  return result();
}
