#include <topofem/active_nematic/parameters.h>
#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/fem/field_output.h>
#include <topofem/fem/maxwell_parameters.h>
#include <topofem/fem/seeded_noise.h>
#include <topofem/mesh/mesh.h>
#include <topofem/stokes/stokes_solver.h>

#include <cmath>
#include <complex>
#include <sstream>

namespace topofem
{
  using namespace dealii;

  const std::string active_nematic_restart_may_change =
    "the end time, 'Maximum steps', the output, the postprocessors and the checkpoint settings";
  const std::string active_nematic_fields =
    "Q|order|director|velocity|pressure|vorticity|molecular field|free energy|polymer stress|defects";

  void
  declare_active_nematic_parameters(ParameterHandler &prm)
  {
    Mesh<2>::declare_parameters(prm);
    Mesh<3>::declare_parameters(prm);
    VelocityBoundaryConditions<2>::declare_parameters(prm);

    prm.enter_subsection("Active nematic");
    prm.declare_entry("Order degree", "2", Patterns::Integer(1, 4),
                      "Degree of the continuous Lagrange elements of each component of Q (and of the "
                      "molecular field H, its L2 projection).");
    prm.declare_entry("Velocity degree", "2", Patterns::Integer(2, 4),
                      "Degree k+1 of the Taylor-Hood pair Q(k+1)/Q(k) for velocity and pressure.");

    prm.enter_subsection("Physics");
    prm.declare_entry("Flow", "true", Patterns::Bool(),
                      "false: no flow (v = 0): purely relaxational dynamics d_t Q = Gamma H, with no Stokes "
                      "problem set up; xi, zeta and velocity boundary conditions need the flow and are refused.");
    prm.declare_entry("eta", "1", Patterns::Double(0), "Shear viscosity (> 0).");
    prm.declare_entry("Gamma", "1", Patterns::Double(0),
                      "Rotational mobility of Q: d_t Q = ... + Gamma H (> 0).");
    prm.declare_entry("xi", "0", Patterns::Double(),
                      "Flow-alignment parameter xi_Q of the Beris-Edwards co-rotation. In 2D the "
                      "director of a uniaxial Q of order S has the flow-alignment parameter xi/S: it "
                      "aligns in shear if |xi| > S and tumbles otherwise.");
    prm.declare_entry("zeta", "0", Patterns::Double(),
                      "Activity: the active stress is -zeta Q; zeta > 0 is extensile. 0: passive (no "
                      "active term is assembled).");
    prm.declare_entry("A", "-1", Patterns::Double(),
                      "Landau-de Gennes coefficient of tr Q^2 / 2 (A < 0: nematic in 2D).");
    prm.declare_entry("B", "0", Patterns::Double(),
                      "Coefficient of tr Q^3 / 3 (3D only; tr Q^3 = 0 in 2D, where B must be 0).");
    prm.declare_entry("C", "1", Patterns::Double(0), "Coefficient of (tr Q^2)^2 / 4 (> 0).");
    prm.declare_entry("L1", "1", Patterns::Double(0), "One-constant elasticity L1/2 |grad Q|^2.");
    declare_maxwell_parameters(prm);
    prm.declare_entry("L2", "0", Patterns::Double(),
                      "Second elastic constant: L2/2 |div Q|^2 (splay-bend anisotropy; L1 + L2 > 0).");
    prm.leave_subsection();

    prm.enter_subsection("Initial order");
    prm.declare_entry("Angle", "0", Patterns::Anything(),
                      "Director angle theta(x, y, z): n = (cos theta, sin theta, 0). The constants "
                      "eta, Gamma, xi, zeta, A, B, C, L1, L2, S_eq may be used.");
    prm.declare_entry("Director", "", Patterns::Anything(),
                      "If not empty: the director n(x) as 'Dimension' expressions (normalised); "
                      "replaces 'Angle'.");
    prm.declare_entry("Defects", "", Patterns::Anything(),
                      "Point defects (2D) or straight line defects along z (3D) added to the angle, "
                      "separated by ';': 'charge x0 y0 [phase]' with charge one of +1/2, -1/2, +1, -1 "
                      "(or a multiple of 1/2); each adds charge * atan2(y - y0, x - x0) + phase.");
    prm.declare_entry("Order", "equilibrium", Patterns::Anything(),
                      "Scalar order S of Q = S (n n - I/d): 'equilibrium' (S_eq of A, B, C) or a number.");
    prm.declare_entry("Defect core radius", "0", Patterns::Double(0),
                      "0: S is uniform except S = 0 on a core that falls on a node; r_c > 0: S is "
                      "multiplied by r / sqrt(r^2 + r_c^2) for each defect (r its distance).");
    prm.declare_entry("Random perturbation", "0", Patterns::Double(0),
                      "Amplitude a of a uniform random angle perturbation in [-a, a] at each node.");
    prm.declare_entry("Seed", "1", Patterns::Integer(0),
                      "Seed of the random perturbation; the value at a node depends only on the seed "
                      "and the node's position (the same on any number of processes).");
    prm.leave_subsection();

    prm.enter_subsection("Order boundary conditions");
    prm.declare_entry("Strong anchoring", "", Patterns::Anything(),
                      "Dirichlet conditions Q = S0 (n n - I/d), 'id: kind' separated by ','; kinds: "
                      "initial (keep the initial Q), normal, tangent, angle ('Anchoring angle'), vector "
                      "('Anchoring vector'). Boundaries not listed (and not periodic) are free.");
    prm.declare_entry("Weak anchoring", "", Patterns::Anything(),
                      "Surface energy W/2 |Q - Q0|^2 on 'id: kind' boundaries (kinds as for strong).");
    prm.declare_entry("Anchoring strength", "1", Patterns::Double(0), "W of the weak anchoring.");
    prm.declare_entry("Anchoring order", "equilibrium", Patterns::Anything(),
                      "S0 of the anchored Q0: 'equilibrium' (S_eq) or a number.");
    prm.declare_entry("Anchoring angle", "0", Patterns::Anything(),
                      "Angle a(x) of the 'angle' anchoring, n = (cos a, sin a, 0).");
    prm.declare_entry("Anchoring vector", "1; 0; 0", Patterns::Anything(),
                      "Direction of the 'vector' anchoring: 'Dimension' expressions.");
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    prm.declare_entry("End time", "1", Patterns::Double(0), "The run stops at this time.");
    prm.declare_entry("Time step", "1e-2", Patterns::Double(0),
                      "dt (the first dt if 'Fixed time step' is false).");
    prm.declare_entry("Fixed time step", "true", Patterns::Bool(),
                      "false: dt adapts to 'Tolerance' (local error of the SBDF2 step estimated "
                      "against the extrapolated state).");
    prm.declare_entry("Tolerance", "1e-4", Patterns::Double(0), "Local error per step allowed in max |q|.");
    prm.declare_entry("Minimum time step", "1e-10", Patterns::Double(0),
                      "A step that needs a smaller dt stops the run with an explanation.");
    prm.declare_entry("Maximum time step", "1", Patterns::Double(0), "Upper bound of dt.");
    prm.declare_entry("Maximum steps", "1000000", Patterns::Integer(1), "Step budget of the run.");
    prm.declare_entry("Bulk stabilisation", "auto", Patterns::Anything(),
                      "The implicit operator is Gamma (B + s M): the elasticity B and s times the mass "
                      "matrix, with s q subtracted again explicitly, so that the stiff bulk relaxation "
                      "stays stable at large dt. 'auto': s = 2|A| + |B| sqrt(|A/C|); or a number >= 0.");
    prm.declare_entry("Backflow stabilisation", "auto", Patterns::Anything(),
                      "The elasticity is taken implicitly as Gamma (1 + s_b) B, with Gamma s_b B q "
                      "extrapolated, where s_b bounds the relaxation that backflow (explicit) adds to "
                      "director modes. 'auto': s_b = (|xi| + S)^2 / (2 eta Gamma), S the largest of S_eq "
                      "and the initial and anchored orders; or a number >= 0.");
    prm.leave_subsection();

    declare_field_refinement(prm, "Q", "the director turns by +-pi or +-2 pi; 3D: a cell with a face that a disclination line pierces");
    CheckpointParameters::declare_parameters(prm, active_nematic_restart_may_change);
    StokesSolverParameters::declare_parameters(prm);
    FieldOutput<2>::declare_parameters(prm, active_nematic_fields, "Q, order, director");
    prm.enter_subsection("Output");
    prm.declare_entry("Interval", "0", Patterns::Double(0),
                      "Model time between two frames (0: every step); the first and last are always written.");
    prm.leave_subsection();

    prm.enter_subsection("Postprocessors");
    prm.declare_entry("Count defects", "false", Patterns::Bool(),
                      "2D: each step, the cells around which the director turns by +-pi (charge +-1/2) "
                      "or +-2 pi (+-1); statistics 'Defects', 'Positive defects', 'Negative defects' "
                      "and, with exactly two, 'Defect separation'; every defect with its position "
                      "(the zero of the interpolated Q in its cell) and velocity (matched to the "
                      "previous step's) in defects.csv. 3D: the cell faces pierced by a disclination "
                      "line (the director, carried around the face, comes back reversed); statistics "
                      "'Disclination piercings' and 'Disclination lines' (the piercings joined into connected lines), "
                      "the piercing points (where the largest eigenvalue of the interpolated Q is degenerate on the face) with their "
                      "line in defects.csv, each line's centroid, radius, their rates and its mean normal speed in "
                      "disclination_lines.csv, and the line's segment in each cell it crosses with its local "
                      "normal velocity in disclination_segments.csv.");
    prm.declare_entry("Stop at defect count", "-1", Patterns::Integer(-1),
                      "If >= 0 (with 'Count defects'): the run ends at the first step after the start "
                      "whose defect count (3D: disclination piercings) is this number (e.g. 0: when a pair has annihilated). A run resumed "
                      "from the checkpoint of that step ends at once, without a step.");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  std::map<std::string, double>
  NematicPhysics::constants(const unsigned int dim) const
  {
    return {{"eta", eta},   {"Gamma", Gamma}, {"xi", xi},     {"zeta", zeta}, {"A", bulk.A},
            {"B", bulk.B},  {"C", bulk.C},    {"L1", L1},     {"L2", L2},
            {"S_eq", dim == 2 ? bulk.equilibrium_order<2>() : bulk.equilibrium_order<3>()}};
  }

  template <int dim>
  double
  InitialOrder<dim>::defect_angle(const Point<dim> &x) const
  {
    // Not periodic: sum_j k_j atan2(y - y_j, x - x_j). Periodic in x (period
    // Lx): the strip field k_j arg sin(u_j), u_j = pi (z - z_j) / Lx, which
    // sums the images along x. Periodic in x and y: arg of the Jacobi theta
    // function theta_1(u_j) (product form, nome q = exp(-pi Ly / Lx)), which
    // sums the images along y too, minus the linear term that makes a
    // neutral set exactly periodic in y:
    //   theta = sum_j k_j arg theta_1(u_j) - 2 pi y sum_j k_j x_j / (Lx Ly).
    // Branch jumps are multiples of 2 pi k_j, invisible to Q (k_j in Z/2).
    const double Lx = period[0], Ly = period[1];
    double       theta = 0;
    if (Lx == 0)
      {
        for (const NematicDefect &d : defects)
          theta += d.charge * std::atan2(x[1] - d.y0, x[0] - d.x0) + d.phase;
        return theta;
      }
    const double q = Ly > 0 ? std::exp(-M_PI * Ly / Lx) : 0.;
    double       moment = 0;
    for (const NematicDefect &d : defects)
      {
        const std::complex<double> u(M_PI * (x[0] - d.x0) / Lx, M_PI * (x[1] - d.y0) / Lx);
        double                     angle = std::arg(std::sin(u));
        for (unsigned int n = 1; q > 0 && n <= 40; ++n)
          {
            const double q2n = std::pow(q, 2 * n);
            if (q2n < 1e-17 * std::exp(-2 * std::abs(u.imag())))
              break;
            angle += std::arg(1. - q2n * std::exp(2. * std::complex<double>(0, 1) * u)) +
                     std::arg(1. - q2n * std::exp(-2. * std::complex<double>(0, 1) * u));
          }
        theta += d.charge * angle + d.phase;
        moment += d.charge * d.x0;
      }
    if (Ly > 0)
      theta -= 2 * M_PI * x[1] * moment / (Lx * Ly);
    return theta;
  }

  template <int dim>
  Tensor<2, dim>
  InitialOrder<dim>::value(const Point<dim> &x) const
  {
    Tensor<1, dim> n;
    double         S = order;
    if (director)
      for (unsigned int d = 0; d < dim; ++d)
        n[d] = director->value(x, d);
    else
      {
        double theta = angle->value(x) + defect_angle(x);
        for (const NematicDefect &d : defects)
          {
            // The distance to the nearest periodic image of the core.
            double offset[2] = {x[0] - d.x0, x[1] - d.y0};
            for (unsigned int k = 0; k < 2; ++k)
              if (period[k] > 0)
                offset[k] -= period[k] * std::round(offset[k] / period[k]);
            const double r = std::hypot(offset[0], offset[1]);
            if (r < 1e-10 * (1 + std::hypot(d.x0, d.y0)))
              return Tensor<2, dim>(); // the core: Q = 0
            if (core_radius > 0)
              S *= r / std::sqrt(r * r + core_radius * core_radius);
          }
        if (random_amplitude > 0)
          theta += random_amplitude * seeded_uniform(seed, x);
        n[0] = std::cos(theta);
        n[1] = std::sin(theta);
      }
    const double norm = n.norm();
    return norm > 0 ? nematic::uniaxial<dim>(S, n / norm) : Tensor<2, dim>();
  }

  namespace
  {
    std::vector<NematicDefect>
    parse_nematic_defects(const std::string &entry, const std::string &text)
    {
      std::vector<NematicDefect> defects;
      for (const std::string &item : split_list(text, ';'))
        {
          std::istringstream in(item);
          std::string        charge;
          NematicDefect      d;
          in >> charge >> d.x0 >> d.y0;
          if (in.fail())
            throw InputError(entry, "cannot read the defect '" + item + "'; expected 'charge x0 y0 [phase]'");
          if (!(in >> d.phase))
            d.phase = 0;
          std::string rest;
          in.clear();
          if (in >> rest)
            throw InputError(entry, "cannot read the defect '" + item + "': '" + rest + "' is left over");
          // The charge: k/2 written as +1/2, -1/2, 1, -1, 0.5, ...
          double      value = 0;
          std::size_t used  = 0;
          try
            {
              const auto slash = charge.find('/');
              if (slash == std::string::npos)
                value = std::stod(charge, &used);
              else
                {
                  std::size_t used_denominator = 0;
                  value = std::stod(charge.substr(0, slash), &used) /
                          std::stod(charge.substr(slash + 1), &used_denominator);
                  used += 1 + used_denominator;
                }
            }
          catch (...)
            {
              used = 0;
            }
          const double twice = 2 * value;
          if (used != charge.size() || !std::isfinite(value) || value == 0 ||
              std::abs(twice - std::round(twice)) > 1e-12)
            throw InputError(entry, "the charge '" + charge + "' of '" + item +
                                      "' is not a non-zero multiple of 1/2 (e.g. +1/2, -1/2, 1, -1)");
          d.charge = value;
          defects.push_back(d);
        }
      return defects;
    }

    // `word` (which gives `value_for_word`) or a finite number >= 0.
    double
    number_or(const std::string &entry, const std::string &text, const std::string &word, const double value_for_word)
    {
      if (text == word)
        return value_for_word;
      std::size_t used  = 0;
      double      value = -1;
      try
        {
          value = std::stod(text, &used);
        }
      catch (...)
        {}
      if (used == 0 || used != text.size() || !(value >= 0) || !std::isfinite(value))
        throw InputError(entry, "'" + text + "' is neither '" + word + "' nor a number >= 0");
      return value;
    }
  } // namespace

  template <int dim>
  void
  ActiveNematicParameters<dim>::parse(ParameterHandler &prm)
  {
    const std::string section = "Active nematic/";
    prm.enter_subsection("Active nematic");
    order_degree    = prm.get_integer("Order degree");
    velocity_degree = prm.get_integer("Velocity degree");
    if (order_degree > velocity_degree)
      throw InputError(section + "Order degree", "may not exceed the velocity degree (" +
                                                   std::to_string(velocity_degree) + "): both share one quadrature");

    prm.enter_subsection("Physics");
    physics.flow   = prm.get_bool("Flow");
    physics.eta    = prm.get_double("eta");
    physics.Gamma  = prm.get_double("Gamma");
    physics.xi     = prm.get_double("xi");
    physics.zeta   = prm.get_double("zeta");
    physics.bulk.A = prm.get_double("A");
    physics.bulk.B = prm.get_double("B");
    physics.bulk.C = prm.get_double("C");
    physics.L1     = prm.get_double("L1");
    physics.L2     = prm.get_double("L2");
    const MaxwellParameters polymer = parse_maxwell_parameters(prm, section + "Physics/");
    physics.polymer_viscosity      = polymer.viscosity;
    physics.relaxation_time        = polymer.relaxation_time;
    physics.initial_polymer_stress = polymer.initial_stress;
    if (physics.viscoelastic() && !physics.flow)
      throw InputError(section + "Physics/Polymer viscosity", "the Maxwell stress needs the flow ('Flow = true')");
    if (physics.eta <= 0)
      throw InputError(section + "Physics/eta", "the viscosity must be positive");
    if (!physics.flow && physics.zeta != 0)
      throw InputError(section + "Physics/zeta", "the active stress -zeta Q acts only through the flow; it needs "
                                                 "'Flow = true'");
    if (!physics.flow && physics.xi != 0)
      throw InputError(section + "Physics/xi", "flow alignment needs the flow ('Flow = true')");
    if (physics.Gamma <= 0)
      throw InputError(section + "Physics/Gamma", "the rotational mobility must be positive");
    if (physics.bulk.C <= 0)
      throw InputError(section + "Physics/C", "must be positive (the bulk energy must be bounded below)");
    if (dim == 2 && physics.bulk.B != 0)
      throw InputError(section + "Physics/B", "tr Q^3 = 0 in 2D: B has no effect there and must be 0");
    if (physics.L1 <= 0 || physics.L1 + physics.L2 <= 0)
      throw InputError(section + "Physics/L2", "L1 and L1 + L2 must be positive (the elastic energy must be "
                                               "bounded below and control grad Q)");
    const double S_eq      = physics.bulk.equilibrium_order<dim>();
    const auto   constants = physics.constants(dim);
    prm.leave_subsection();

    prm.enter_subsection("Initial order");
    initial.angle = parse_expression<dim>(section + "Initial order/Angle", prm.get("Angle"), 1, constants);
    if (!prm.get("Director").empty())
      initial.director = parse_expression<dim>(section + "Initial order/Director",
                                               first_components(prm.get("Director"), dim), dim, constants);
    initial.defects          = parse_nematic_defects(section + "Initial order/Defects", prm.get("Defects"));
    initial.order            = number_or(section + "Initial order/Order", prm.get("Order"), "equilibrium", S_eq);
    initial.core_radius      = prm.get_double("Defect core radius");
    initial.random_amplitude = prm.get_double("Random perturbation");
    initial.seed             = prm.get_integer("Seed");
    if (initial.director && (!initial.defects.empty() || initial.random_amplitude > 0))
      throw InputError(section + "Initial order/Director",
                       "defects and random perturbations act on the angle; give 'Angle' instead of 'Director'");
    if (initial.order == 0 && prm.get("Order") == "equilibrium")
      throw InputError(section + "Initial order/Order",
                       "'equilibrium' is S_eq = 0 for these A, B, C (isotropic phase): give the order as a number");
    prm.leave_subsection();

    prm.enter_subsection("Order boundary conditions");
    const std::string bc = section + "Order boundary conditions/";
    order_bc.strong = parse_anchoring(bc + "Strong anchoring", prm.get("Strong anchoring"));
    order_bc.weak   = parse_anchoring(bc + "Weak anchoring", prm.get("Weak anchoring"));
    for (const auto &[id, kind] : order_bc.weak)
      if (order_bc.strong.count(id))
        throw InputError(bc + "Weak anchoring", "boundary " + std::to_string(id) + " also has strong anchoring");
    for (const auto &anchoring : {order_bc.strong, order_bc.weak})
      for (const auto &[id, kind] : anchoring)
        if (dim == 3 && kind == Anchoring::tangent)
          throw InputError(bc + "Strong anchoring", "'tangent' anchoring is defined in 2D only; use 'vector' or "
                                                    "'angle' in 3D");
    order_bc.weak_strength = prm.get_double("Anchoring strength");
    order_bc.order  = number_or(bc + "Anchoring order", prm.get("Anchoring order"), "equilibrium", S_eq);
    order_bc.angle  = parse_expression<dim>(bc + "Anchoring angle", prm.get("Anchoring angle"), 1, constants);
    order_bc.vector = parse_expression<dim>(bc + "Anchoring vector", first_components(prm.get("Anchoring vector"), dim),
                                            dim, constants);
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    time.end_time      = prm.get_double("End time");
    time.initial_step  = prm.get_double("Time step");
    time.fixed_step    = prm.get_bool("Fixed time step");
    time.tolerance     = prm.get_double("Tolerance");
    time.minimum_step  = prm.get_double("Minimum time step");
    time.maximum_step  = prm.get_double("Maximum time step");
    time.maximum_steps = prm.get_integer("Maximum steps");
    if (time.initial_step <= 0)
      throw InputError(section + "Time stepping/Time step", "must be positive");
    if (!time.fixed_step && time.tolerance <= 0)
      throw InputError(section + "Time stepping/Tolerance", "must be positive (or set 'Fixed time step')");
    for (const auto &[name, target] : {std::pair{"Bulk stabilisation", &time.bulk_stabilisation},
                                       std::pair{"Backflow stabilisation", &time.backflow_stabilisation}})
      *target = number_or(section + "Time stepping/" + name, prm.get(name), "auto", -1);
    prm.leave_subsection();

    refinement = parse_field_refinement(prm, section);

    prm.enter_subsection("Output");
    output_interval = prm.get_double("Interval");
    prm.leave_subsection();
    prm.enter_subsection("Postprocessors");
    count_defects   = prm.get_bool("Count defects");
    stop_at_defects = prm.get_integer("Stop at defect count");
    if (stop_at_defects >= 0 && !count_defects)
      throw InputError(section + "Postprocessors/Stop at defect count", "needs 'Count defects = true'");
    prm.leave_subsection();
    checkpoint.parse_parameters(prm);
    prm.leave_subsection();
  }

  template struct InitialOrder<2>;
  template struct InitialOrder<3>;
  template struct ActiveNematicParameters<2>;
  template struct ActiveNematicParameters<3>;
} // namespace topofem
