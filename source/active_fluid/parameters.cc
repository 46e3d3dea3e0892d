#include <deal.II/lac/vector.h>

#include <topofem/active_fluid/parameters.h>
#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/fem/field_output.h>
#include <topofem/fem/seeded_noise.h>
#include <topofem/mesh/mesh.h>
#include <topofem/stokes/stokes_solver.h>

#include <cmath>
#include <random>
#include <sstream>

namespace topofem
{
  using namespace dealii;

  const std::string active_fluid_fields =
    "polarity|polarity magnitude|velocity|pressure|vorticity|strain rate|molecular field|"
    "frank energy|partition|defects|polymer stress";

  void
  declare_field_refinement(ParameterHandler &prm, const std::string &field, const std::string &defect_cells)
  {
    prm.enter_subsection("Mesh refinement");
    prm.declare_entry("Refine every", "0", Patterns::Integer(0),
                      "Adapt the mesh to the field (Kelly indicator of " + field + ") every N steps; 0: never.");
    prm.declare_entry("Refine fraction", "0.3", Patterns::Double(0, 1), "Fraction of cells refined.");
    prm.declare_entry("Coarsen fraction", "0.1", Patterns::Double(0, 1), "Fraction of cells coarsened.");
    prm.declare_entry("Minimum level", "0", Patterns::Integer(0), "No cell is coarsened below this level.");
    prm.declare_entry("Maximum level", "8", Patterns::Integer(0), "No cell is refined beyond this level.");
    prm.declare_entry("Refine at defects", "false", Patterns::Bool(),
                      "Besides the Kelly fraction, refine every cell that holds a defect (2D: a cell "
                      "around which " + defect_cells + ") and its face neighbours, up to 'Maximum level', "
                      "and never coarsen them, so that the cores are resolved at the finest level. The "
                      "statistics get 'Min level at defects' (the coarsest defect cell; -1 without defects).");
    prm.leave_subsection();
  }

  PolarityRefinement
  parse_field_refinement(ParameterHandler &prm, const std::string &section)
  {
    PolarityRefinement refinement;
    prm.enter_subsection("Mesh refinement");
    refinement.every            = prm.get_integer("Refine every");
    refinement.refine_fraction  = prm.get_double("Refine fraction");
    refinement.coarsen_fraction = prm.get_double("Coarsen fraction");
    refinement.minimum_level    = prm.get_integer("Minimum level");
    refinement.maximum_level    = prm.get_integer("Maximum level");
    refinement.at_defects       = prm.get_bool("Refine at defects");
    if (refinement.at_defects && refinement.every == 0)
      throw InputError(section + "Mesh refinement/Refine at defects",
                       "needs 'Refine every' > 0 (the mesh is adapted only every N steps)");
    if (refinement.refine_fraction + refinement.coarsen_fraction > 1)
      throw InputError(section + "Mesh refinement/Refine fraction",
                       "refine and coarsen fractions must add up to at most 1");
    prm.leave_subsection();
    return refinement;
  }

  void
  declare_active_fluid_parameters(ParameterHandler &prm)
  {
    Mesh<2>::declare_parameters(prm);
    Mesh<3>::declare_parameters(prm);
    VelocityBoundaryConditions<2>::declare_parameters(prm);

    prm.enter_subsection("Active fluid");
    MovingMeshParameters::declare_parameters(prm, false);
    prm.declare_entry("Polarity degree", "2", Patterns::Integer(1, 4),
                      "Degree of the continuous Lagrange elements of each polarity component "
                      "(and of the molecular field h, its L2 projection).");
    prm.declare_entry("Velocity degree", "2", Patterns::Integer(2, 4),
                      "Degree k+1 of the Taylor-Hood pair Q(k+1)/Q(k) for velocity and pressure.");

    prm.enter_subsection("Physics");
    prm.declare_entry("eta", "1", Patterns::Double(0), "Shear viscosity (> 0).");
    declare_maxwell_parameters(prm);
    prm.declare_entry("gamma", "1", Patterns::Double(0), "Rotational viscosity (> 0).");
    prm.declare_entry("nu", "0", Patterns::Double(), "Flow-alignment parameter (|nu| > 1: flow aligning).");
    prm.declare_entry("zeta", "0", Patterns::Double(),
                      "Active stress coefficient: the active stress is -zeta_eff dmu q with "
                      "zeta_eff = zeta + nu gamma lambda; zeta dmu > 0 is extensile.");
    prm.declare_entry("dmu", "0", Patterns::Anything(),
                      "Chemical potential difference dmu(x, t): an expression in x, y, (z,) t. "
                      "0 makes the run passive (no active term is assembled).");
    prm.declare_entry("lambda", "0", Patterns::Double(),
                      "Active polar coupling; enters only through zeta_eff.");
    prm.declare_entry("Ks", "1", Patterns::Double(0), "Splay elastic constant.");
    prm.declare_entry("Kt", "1", Patterns::Double(0), "Twist elastic constant (3D only).");
    prm.declare_entry("Kb", "1", Patterns::Double(0), "Bend elastic constant.");
    prm.declare_entry("External force", "0; 0; 0", Patterns::Anything(),
                      "External force density f_ext: 'Dimension' expressions in x, y, (z,) t.");
    prm.declare_entry("Polarity source", "", Patterns::Anything(),
                      "If not empty: a source s(x, t) of the polarity equation ('Dimension' "
                      "expressions in x, y, (z,) t; the model constants may be used), added to d_t p "
                      "as (I - p p) s, for manufactured solutions.");
    prm.leave_subsection();

    prm.enter_subsection("Initial polarity");
    prm.declare_entry("Angle", "0", Patterns::Anything(),
                      "In-plane angle theta(x, y, z) of p = (cos theta, sin theta, 0). The "
                      "constants eta, gamma, nu, zeta, lambda, Ks, Kt, Kb, zeta_eff may be used.");
    prm.declare_entry("Vector", "", Patterns::Anything(),
                      "If not empty: p(x) as 'Dimension' expressions (normalised at each node); "
                      "replaces 'Angle'.");
    prm.declare_entry("Defects", "", Patterns::Anything(),
                      "Point defects (2D) or line defects along z (3D) added to the angle, "
                      "separated by ';': 'aster x0 y0', 'vortex x0 y0', 'spiral x0 y0 psi', "
                      "'antivortex x0 y0' (charge -1). Each adds charge * atan2(y - y0, x - x0) + psi.");
    prm.declare_entry("Defect core radius", "0", Patterns::Double(0),
                      "0: point (line) defects, |p| = 1 except p = 0 on a core that falls on a "
                      "node. r_c > 0: a smooth core, |p| = r/sqrt(r^2 + r_c^2) around each defect "
                      "(r the distance to it), so that a mesh finer than r_c resolves it (later "
                      "steps renormalise nodes with |p| >= 1/2).");
    prm.declare_entry("Random perturbation", "0", Patterns::Double(0),
                      "Amplitude a of a uniform random angle perturbation in [-a, a] at each node.");
    prm.declare_entry("Seed", "1", Patterns::Integer(0),
                      "Seed of the random perturbation; the value at a node depends only on the "
                      "seed and the node's position, so runs on any number of processes agree.");
    prm.declare_entry("File", "", Patterns::Anything(),
                      "If not empty: p read from a file, replacing Angle, Vector, Defects and the "
                      "perturbation. A TopoFEM field output (.vtu, .pvtu, or a .pvd: its last frame) is "
                      "evaluated exactly on its cells; meshfree point data (TopoSPAM/OpenFPM .vtp, .pvtp, "
                      ".csv) are interpolated by moving least squares (third order; periodic images along "
                      "periodic mesh directions). Then p is normalised at the nodes (where |p| >= 1/2; a "
                      "melted defect core is kept). Relative names: the working directory, then TopoFEM's "
                      "source directory ($TOPOFEM_SOURCE_DIR is replaced by it).");
    prm.declare_entry("Field", "auto", Patterns::Anything(),
                      "The point array of 'File' that holds p; 'auto': 'polarity' (TopoFEM) or "
                      "'00-Polarization' (TopoSPAM). Vectors of 3 components with z = 0 serve a 2D scene.");
    prm.leave_subsection();

    prm.enter_subsection("Polarity boundary conditions");
    prm.declare_entry("Strong anchoring", "", Patterns::Anything(),
                      "Dirichlet conditions for p, 'id: kind' separated by ','; kinds: initial "
                      "(keep the initial p), normal, tangent, angle ('Anchoring angle'), vector "
                      "('Anchoring vector'). Boundaries not listed (and not periodic) are free.");
    prm.declare_entry("Weak anchoring", "", Patterns::Anything(),
                      "Robin conditions: the surface energy W/2 |p - p0|^2 on 'id: kind' boundaries "
                      "(kinds as for strong anchoring).");
    prm.declare_entry("Anchoring strength", "1", Patterns::Double(0), "W of the weak anchoring.");
    prm.declare_entry("Anchoring angle", "0", Patterns::Anything(),
                      "Angle a(x) of the 'angle' anchoring, p = (cos a, sin a, 0).");
    prm.declare_entry("Anchoring vector", "1; 0; 0", Patterns::Anything(),
                      "Direction of the 'vector' anchoring: 'Dimension' expressions.");
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    prm.declare_entry("Integrator", "IMEX BDF2", Patterns::Selection("IMEX BDF2|IMEX BDF3|explicit ABM2"),
                      "'IMEX BDF2': second-order BDF with the Frank elasticity implicit and the "
                      "flow coupling extrapolated (stable at dt >> gamma h^2/K); 'IMEX BDF3': the same "
                      "at third order (quadratic extrapolation; with the extrapolated coupling stable at "
                      "any dt while 'Backflow stabilisation' s <= 1, i.e. gamma (1 + |nu|)^2 <= 4 eta "
                      "for 'auto'), for tight tolerances; 'explicit ABM2': "
                      "Adams-Bashforth-Moulton predictor-corrector as in TopoSPAM (two Stokes "
                      "solves per step, dt ~ gamma h^2/K). Both adapt dt to 'Tolerance'.");
    prm.declare_entry("Start time", "0", Patterns::Anything(),
                      "Model time of the initial state: a number, or 'file': the time of the frame "
                      "'Initial polarity/File' (its TimeValue or TIME array, or its .pvd time).");
    prm.declare_entry("End time", "1", Patterns::Double(0), "The run stops at this time.");
    prm.declare_entry("Initial time step", "1e-3", Patterns::Double(0), "First dt.");
    prm.declare_entry("Tolerance", "1e-5", Patterns::Double(0),
                      "Local error per step allowed in max |p| (absolute; p is a unit vector).");
    prm.declare_entry("Minimum time step", "1e-12", Patterns::Double(0),
                      "A step that needs a smaller dt stops the run with an explanation.");
    prm.declare_entry("Maximum time step", "1", Patterns::Double(0), "Upper bound of dt.");
    prm.declare_entry("Fixed time step", "false", Patterns::Bool(),
                      "true: every step uses 'Initial time step' (no error control), for time "
                      "convergence studies.");
    prm.declare_entry("Maximum steps", "1000000", Patterns::Integer(1), "Step budget of the run.");
    prm.declare_entry("Nodal length", "unit", Patterns::Selection("unit|initial"),
                      "After each accepted step p is rescaled at the nodes, removing the step's drift "
                      "off the sphere. 'unit': to length 1, the constraint |p| = 1 (nodes with |p| < 1/2, "
                      "melted defect cores, are left as they are). 'initial': to the length the node had "
                      "before the step, so that every node keeps its initial length: a smooth defect core "
                      "('Initial polarity/Defect core radius') keeps its profile, and an aster with one "
                      "stays flow-free. The length profile does not move with a defect: for defects that "
                      "stay in place. Nodes added by mesh refinement keep their interpolated length.");
    prm.declare_entry("Step control", "I", Patterns::Selection("I|PI"),
                      "How an accepted step's error e sets the next dt (q the step's order): 'I': dt "
                      "(1/e)^(1/(q+1)); 'PI': Gustafsson's PI controller, dt (1/e)^(0.7/(q+1)) "
                      "e_last^(0.4/(q+1)), which damps the accept/reject cycles of 'I' at a stability "
                      "limit (explicit ABM2 on a stiff case: 30% fewer attempts). Both: factor 0.9, at "
                      "most 2x, and no growth right after a rejection.");
    prm.declare_entry("Flow coupling", "extrapolated", Patterns::Selection("extrapolated|implicit"),
                      "IMEX BDF2/BDF3: 'extrapolated': the explicit remainder (flow coupling, advection, "
                      "activity) is extrapolated from the last states, one Stokes solve per step; "
                      "'implicit': it is evaluated at the new state, by an Anderson-accelerated "
                      "fixed-point iteration that solves the Stokes problem at each iterate (the fully "
                      "implicit BDF step, without the extrapolation's error and stability limit). A step "
                      "whose iteration does not converge is rejected and retried with a smaller dt.");
    prm.declare_entry("Coupling tolerance", "0.01", Patterns::Double(0, 1),
                      "'Flow coupling = implicit': the iteration stops when its last correction of p "
                      "(max over the nodes) is below this fraction of 'Tolerance'.");
    prm.declare_entry("Coupling iterations", "20", Patterns::Integer(1, 1000),
                      "'Flow coupling = implicit': the most fixed-point iterations of a step.");
    prm.declare_entry("Backflow stabilisation", "auto", Patterns::Anything(),
                      "IMEX: the implicit operator is (1 + s) B/gamma, B the Frank operator; s bounds "
                      "the relaxation added by backflow, whose flow coupling is extrapolated. 'auto': "
                      "s = gamma (1 + |nu|)^2 / (4 eta), which keeps the scheme stable at any dt; or a "
                      "number >= 0.");
    prm.leave_subsection();

    declare_field_refinement(prm, "p", "p winds by +-2 pi; 3D: a cell with a face that a line defect pierces");
    CheckpointParameters::declare_parameters(
      prm, "the end time, 'Maximum steps', the output, the postprocessors and the checkpoint settings");
    StokesSolverParameters::declare_parameters(prm, "auto");
    FieldOutput<2>::declare_parameters(prm, active_fluid_fields, "polarity, velocity");
    prm.enter_subsection("Output");
    prm.declare_entry("Interval", "0", Patterns::Double(0),
                      "Model time between two frames (0: every step); the first and the last "
                      "state are always written.");
    prm.leave_subsection();

    prm.enter_subsection("Postprocessors");
    prm.declare_entry("Mode wave vector", "", Patterns::Anything(),
                      "If not empty, 'kx, ky(, kz)': the statistics get the amplitude of the "
                      "Fourier mode exp(i k.x) of polarity component 'Mode component'.");
    prm.declare_entry("Mode component", "1", Patterns::Integer(0, 2), "Polarity component of the mode.");
    prm.declare_entry("Exact velocity", "", Patterns::Anything(),
                      "If not empty: a velocity field ('Dimension' expressions; the model "
                      "constants may be used) against which the relative L2 velocity error is "
                      "reported each step, and the relative H1-seminorm error (gradients of the "
                      "expression by fourth-order differences).");
    prm.declare_entry("Exact polarity", "", Patterns::Anything(),
                      "If not empty: a polarity field ('Dimension' expressions in x, y, (z,) t; the "
                      "model constants may be used) against which the relative L2 and H1-seminorm "
                      "errors of p are reported each step.");
    prm.declare_entry("Rotation axis", "", Patterns::Anything(),
                      "If not empty, the axis 'x0, y0' (2D: through (x0, y0), along z) or "
                      "'x0, y0, z0; ax, ay, az' (3D): the statistics get 'Angular velocity', the "
                      "least-squares rigid rotation rate of the flow about it, "
                      "int (r x v).a dV / int |r|^2 dV with r the distance vector from the axis "
                      "(angular momentum over moment of inertia, for unit density).");
    prm.declare_entry("Count defects", "false", Patterns::Bool(),
                      "Each step, 2D: 'Defects', the cells around which p winds by +-2 pi (point "
                      "defects); 3D: 'Defect line faces', the cell faces around which the projection "
                      "of p onto the face winds by +-2 pi (a straight line through n layers of cells "
                      "pierces n + 1 faces; each face counts once, also on adaptive meshes), and the "
                      "line defects traced through them: 'Defect lines' (connected curves, periodic "
                      "images joined) and 'Defect line length' (the polylines through the piercing "
                      "points, the zeros of the interpolated projection of p). The output field "
                      "'defects' writes the positions with each frame (defects/defects-N.txt: x, y, "
                      "charge; 3D defects/defects-N.vtp: the lines).");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  template <int dim>
  std::map<std::string, double>
  ActiveFluidPhysics<dim>::constants() const
  {
    return {{"eta", eta},        {"gamma", gamma},        {"nu", nu},           {"zeta", zeta},
            {"lambda", lambda},  {"Ks", frank.splay},     {"Kt", frank.twist},  {"Kb", frank.bend},
            {"zeta_eff", zeta_eff()}};
  }

  std::map<unsigned int, Anchoring>
  parse_anchoring(const std::string &entry, const std::string &text)
  {
    static const std::map<std::string, Anchoring> kinds = {{"initial", Anchoring::initial},
                                                           {"normal", Anchoring::normal},
                                                           {"tangent", Anchoring::tangent},
                                                           {"angle", Anchoring::angle},
                                                           {"vector", Anchoring::vector}};
    std::map<unsigned int, Anchoring> result;
    for (const std::string &item : split_list(text, ','))
      {
        const auto colon = item.find(':');
        if (colon == std::string::npos)
          throw InputError(entry, "'" + item + "' is not of the form 'id: kind'");
        const auto ids  = parse_boundary_ids(entry, item.substr(0, colon));
        std::vector<std::string> kind;
        std::istringstream       words(item.substr(colon + 1));
        for (std::string word; words >> word;)
          kind.push_back(word);
        if (ids.size() != 1 || kind.size() != 1 || !kinds.count(kind[0]))
          throw InputError(entry, "'" + item +
                                    "' is not of the form 'id: kind' with kind one of initial, "
                                    "normal, tangent, angle, vector");
        result[ids[0]] = kinds.at(kind[0]);
      }
    return result;
  }

  namespace
  {
    std::vector<PolarityDefect>
    parse_defects(const std::string &entry, const std::string &text)
    {
      std::vector<PolarityDefect> defects;
      for (const std::string &item : split_list(text, ';'))
        {
          std::istringstream in(item);
          PolarityDefect     d;
          in >> d.kind >> d.x0 >> d.y0;
          if (d.kind == "spiral")
            in >> d.phase;
          else if (d.kind == "vortex")
            d.phase = M_PI / 2;
          else if (d.kind == "antivortex")
            d.charge = -1;
          else if (d.kind != "aster")
            throw InputError(entry, "unknown defect '" + d.kind +
                                      "'; use aster x0 y0, vortex x0 y0, spiral x0 y0 psi, antivortex x0 y0");
          std::string rest;
          if (in.fail() || (in >> rest))
            throw InputError(entry, "cannot read the defect '" + item + "'");
          defects.push_back(d);
        }
      return defects;
    }
  } // namespace

  template <int dim>
  Tensor<1, dim>
  InitialPolarity<dim>::value(const Point<dim> &x) const
  {
    Tensor<1, dim> p;
    if (from_file)
      {
        dealii::Vector<double> values(dim);
        from_file->vector_value(x, values);
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = values[d];
        const double norm = p.norm();
        return norm >= melted_core_length ? p / norm : p;
      }
    if (vector)
      {
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = vector->value(x, d);
      }
    else
      {
        double theta = angle->value(x);
        for (const PolarityDefect &d : defects)
          {
            // The direction is undefined on the core: p = 0 there (a node on a
            // core keeps |p| = 0; nothing divides by it).
            if (std::hypot(x[0] - d.x0, x[1] - d.y0) < 1e-10 * (1 + std::hypot(d.x0, d.y0)))
              return Tensor<1, dim>();
            theta += d.charge * std::atan2(x[1] - d.y0, x[0] - d.x0) + d.phase;
          }
        if (random_amplitude > 0)
          theta += random_amplitude * seeded_uniform(seed, x);
        p[0] = std::cos(theta);
        p[1] = std::sin(theta);
      }
    const double norm = p.norm();
    double       core = 1; // the smooth cores' |p|
    if (!vector && core_radius > 0)
      for (const PolarityDefect &d : defects)
        {
          const double r = std::hypot(x[0] - d.x0, x[1] - d.y0);
          core *= r / std::sqrt(r * r + core_radius * core_radius);
        }
    return norm > 0 ? p * (core / norm) : p;
  }

  template <int dim>
  void
  ActiveFluidParameters<dim>::parse(ParameterHandler &prm)
  {
    const std::string section = "Active fluid/";
    prm.enter_subsection("Active fluid");
    moving_mesh.parse_parameters(prm, "Active fluid", dim, false);
    polarity_degree = prm.get_integer("Polarity degree");
    velocity_degree = prm.get_integer("Velocity degree");

    prm.enter_subsection("Physics");
    physics.eta    = prm.get_double("eta");
    physics.gamma  = prm.get_double("gamma");
    physics.nu     = prm.get_double("nu");
    physics.zeta   = prm.get_double("zeta");
    physics.lambda = prm.get_double("lambda");
    physics.frank.splay = prm.get_double("Ks");
    physics.frank.twist = prm.get_double("Kt");
    physics.frank.bend  = prm.get_double("Kb");
    physics.polymer = parse_maxwell_parameters(prm, section + "Physics/");
    if (physics.eta <= 0)
      throw InputError(section + "Physics/eta", "the viscosity must be positive");
    if (physics.gamma <= 0)
      throw InputError(section + "Physics/gamma", "the rotational viscosity must be positive");
    const auto constants = physics.constants();
    if (prm.get("dmu") != "0")
      physics.dmu = parse_expression<dim>(section + "Physics/dmu", prm.get("dmu"), 1, constants);
    const std::string force = first_components(prm.get("External force"), dim);
    bool              zero  = true;
    for (const std::string &c : split_list(force, ';'))
      zero = zero && c == "0";
    if (!zero)
      physics.external_force = parse_expression<dim>(section + "Physics/External force", force, dim, constants);
    if (!prm.get("Polarity source").empty())
      physics.polarity_source = parse_expression<dim>(section + "Physics/Polarity source",
                                                      first_components(prm.get("Polarity source"), dim), dim,
                                                      constants);
    prm.leave_subsection();

    prm.enter_subsection("Initial polarity");
    initial.angle = parse_expression<dim>(section + "Initial polarity/Angle", prm.get("Angle"), 1, constants);
    if (!prm.get("Vector").empty())
      initial.vector = parse_expression<dim>(section + "Initial polarity/Vector",
                                             first_components(prm.get("Vector"), dim), dim, constants);
    initial.defects          = parse_defects(section + "Initial polarity/Defects", prm.get("Defects"));
    initial.random_amplitude = prm.get_double("Random perturbation");
    initial.core_radius      = prm.get_double("Defect core radius");
    initial.seed             = prm.get_integer("Seed");
    if (initial.vector && (!initial.defects.empty() || initial.random_amplitude > 0))
      throw InputError(section + "Initial polarity/Vector",
                       "defects and random perturbations act on the angle; give 'Angle' instead of 'Vector'");
    if (!prm.get("File").empty())
      {
        if (initial.vector || !initial.defects.empty() || initial.random_amplitude > 0)
          throw InputError(section + "Initial polarity/File",
                           "a polarity read from a file replaces 'Vector', 'Defects' and 'Random perturbation': "
                           "give either the file or those");
        initial.file = std::make_shared<PolarityFile<dim>>(section + "Initial polarity/File", prm.get("File"),
                                                           prm.get("Field"));
      }
    else if (prm.get("Field") != "auto")
      throw InputError(section + "Initial polarity/Field", "names the field of 'File', but no file is given");
    prm.leave_subsection();

    prm.enter_subsection("Polarity boundary conditions");
    polarity_bc.strong = parse_anchoring(section + "Polarity boundary conditions/Strong anchoring",
                                         prm.get("Strong anchoring"));
    polarity_bc.weak = parse_anchoring(section + "Polarity boundary conditions/Weak anchoring",
                                       prm.get("Weak anchoring"));
    for (const auto &[id, kind] : polarity_bc.weak)
      if (polarity_bc.strong.count(id))
        throw InputError(section + "Polarity boundary conditions/Weak anchoring",
                         "boundary " + std::to_string(id) + " also has strong anchoring");
    polarity_bc.weak_strength = prm.get_double("Anchoring strength");
    polarity_bc.angle  = parse_expression<dim>(section + "Polarity boundary conditions/Anchoring angle",
                                              prm.get("Anchoring angle"), 1, constants);
    polarity_bc.vector = parse_expression<dim>(section + "Polarity boundary conditions/Anchoring vector",
                                               first_components(prm.get("Anchoring vector"), dim), dim,
                                               constants);
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    time.integrator   = prm.get("Integrator") == "IMEX BDF2"   ? TimeIntegrator::imex_bdf2
                        : prm.get("Integrator") == "IMEX BDF3" ? TimeIntegrator::imex_bdf3
                                                               : TimeIntegrator::explicit_abm2;
    time.end_time     = prm.get_double("End time");
    if (const std::string start = prm.get("Start time"); start == "file")
      {
        if (!initial.file)
          throw InputError(section + "Time stepping/Start time", "'file' needs 'Initial polarity/File'");
        if (!initial.file->time())
          throw InputError(section + "Time stepping/Start time",
                           initial.file->description() + " carries no time (no TimeValue or TIME array): give "
                                                         "the start time as a number");
        time.start_time = *initial.file->time();
      }
    else
      {
        std::size_t used = 0;
        try
          {
            time.start_time = std::stod(start, &used);
          }
        catch (...)
          {}
        if (used == 0 || used != start.size())
          throw InputError(section + "Time stepping/Start time", "'" + start + "' is neither a number nor 'file'");
      }
    time.initial_step = prm.get_double("Initial time step");
    time.tolerance    = prm.get_double("Tolerance");
    time.minimum_step = prm.get_double("Minimum time step");
    time.maximum_step = prm.get_double("Maximum time step");
    time.fixed_step   = prm.get_bool("Fixed time step");
    time.maximum_steps = prm.get_integer("Maximum steps");
    time.keep_nodal_length = prm.get("Nodal length") == "initial";
    time.implicit_coupling = prm.get("Flow coupling") == "implicit";
    time.pi_control        = prm.get("Step control") == "PI";
    time.coupling_tolerance = prm.get_double("Coupling tolerance");
    time.maximum_coupling_iterations = prm.get_integer("Coupling iterations");
    if (prm.get("Backflow stabilisation") != "auto")
      {
        std::size_t used = 0;
        try
          {
            backflow_stabilisation = std::stod(prm.get("Backflow stabilisation"), &used);
          }
        catch (...)
          {}
        if (used == 0 || used != prm.get("Backflow stabilisation").size() || backflow_stabilisation < 0)
          throw InputError(section + "Time stepping/Backflow stabilisation", "must be 'auto' or a number >= 0");
      }
    if (time.implicit_coupling && !time.imex())
      throw InputError(section + "Time stepping/Flow coupling",
                       "'implicit' belongs to the IMEX integrators (explicit ABM2 has no implicit part)");
    if (time.implicit_coupling && time.tolerance <= 0)
      throw InputError(section + "Time stepping/Tolerance",
                       "must be positive with 'Flow coupling = implicit' (its iteration stops at a fraction of it)");
    if (time.initial_step <= 0)
      throw InputError(section + "Time stepping/Initial time step", "must be positive");
    if (time.tolerance <= 0 && !time.fixed_step)
      throw InputError(section + "Time stepping/Tolerance", "must be positive (or set 'Fixed time step')");
    prm.leave_subsection();

    checkpoint.parse_parameters(prm);

    refinement = parse_field_refinement(prm, section);

    prm.enter_subsection("Output");
    output_interval = prm.get_double("Interval");
    prm.leave_subsection();

    prm.enter_subsection("Postprocessors");
    if (!prm.get("Mode wave vector").empty())
      {
        postprocessors.mode = true;
        const Point<dim> k  = parse_point<dim>(section + "Postprocessors/Mode wave vector", prm.get("Mode wave vector"));
        postprocessors.mode_wave_vector = k;
      }
    postprocessors.mode_component = prm.get_integer("Mode component");
    if (postprocessors.mode_component >= dim)
      throw InputError(section + "Postprocessors/Mode component", "must be below the dimension");
    for (const auto &[name, target] : {std::pair{"Exact velocity", &postprocessors.exact_velocity},
                                       std::pair{"Exact polarity", &postprocessors.exact_polarity}})
      if (!prm.get(name).empty())
        {
          *target = parse_expression<dim>(section + "Postprocessors/" + name, first_components(prm.get(name), dim),
                                          dim, constants);
          (*target)->set_formula(AutoDerivativeFunction<dim>::FourthOrder);
        }
    if (const std::string axis = prm.get("Rotation axis"); !axis.empty())
      {
        const std::string entry = section + "Postprocessors/Rotation axis";
        const auto        parts = Utilities::split_string_list(axis, ';');
        if (parts.size() != (dim == 2 ? 1u : 2u))
          throw InputError(entry, dim == 2 ? "expected 'x0, y0' (the axis along z through that point)"
                                           : "expected 'x0, y0, z0; ax, ay, az' (a point and a direction)");
        postprocessors.rotation = true;
        postprocessors.rotation_origin = parse_point<dim>(entry, parts[0]);
        if constexpr (dim == 3)
          {
            const Point<dim> a = parse_point<dim>(entry, parts[1]);
            if (a.norm() == 0)
              throw InputError(entry, "the axis direction must not be zero");
            postprocessors.rotation_axis = a / a.norm();
          }
      }
    postprocessors.defects = prm.get_bool("Count defects");
    prm.leave_subsection();
    prm.leave_subsection();

    // The gel's Maxwell stress is advanced once per step with the flow of the new state
    // (SBDF2): only for IMEX BDF2 steps without trial flows (fixed or adaptive), on a fixed mesh.
    if (physics.polymer.enabled())
      {
        const std::string why = "is not supported with a Maxwell stress ('Physics/Polymer viscosity' > 0) yet";
        if (time.integrator != TimeIntegrator::imex_bdf2)
          throw InputError(section + "Time stepping/Integrator", "'" + std::string(time.integrator == TimeIntegrator::imex_bdf3 ? "IMEX BDF3" : "explicit ABM2") + "' " + why + "; use 'IMEX BDF2'");
        if (time.implicit_coupling)
          throw InputError(section + "Time stepping/Flow coupling", "'implicit' " + why + "; use 'explicit'");
        if (moving_mesh.enabled())
          throw InputError(section + "Moving mesh/" + std::string(moving_mesh.prescribed.empty() ? "Free surfaces" : "Prescribed boundaries"), "a moving mesh " + why);
        if (refinement.every > 0)
          throw InputError(section + "Mesh refinement/Refine every", "adaptive meshes are " + why.substr(3));
      }
  }

  template struct ActiveFluidPhysics<2>;
  template struct ActiveFluidPhysics<3>;
  template struct InitialPolarity<2>;
  template struct InitialPolarity<3>;
  template struct ActiveFluidParameters<2>;
  template struct ActiveFluidParameters<3>;
} // namespace topofem
