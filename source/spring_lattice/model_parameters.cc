// Parameters of the spring-lattice model: declared in "Spring lattice" and
// checked (InputError with the entry's path) before anything is written.
#include <topofem/core/input_error.h>
#include <topofem/spring_lattice/model.h>

#include <random>

namespace topofem::spring_lattice
{
  namespace
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;
    const double big = Double::max_double_value;
    const char  *may_change_on_restart =
      "'Relaxer/Maximum iterations' (a relaxation stopped by the cap continues when it is raised), "
      "the output and the checkpoint settings";
  } // namespace

  SpringLatticeModel::SpringLatticeModel(const unsigned int dimension)
    : dimension(dimension)
  {}

  void
  SpringLatticeModel::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Spring lattice");
    {
      prm.enter_subsection("Lattice");
      prm.declare_entry("Shape", "disk", Selection(LatticeSourceRegistry::names_pattern()),
                        "The reference sheet (its own subsection has its size)." +
                          LatticeSourceRegistry::documentation());
      prm.declare_entry("Node placement", "triangular", Selection("triangular|poisson disk"),
                        "Nodes on a regular triangular lattice (a Fibonacci spiral on the sphere) "
                        "or by Poisson-disk sampling with minimum distance 'Spacing' (seeded).");
      prm.declare_entry("Spacing", "0.1", Double(0., big), "Node spacing of the reference surface.");
      prm.declare_entry("Seed", "1", Integer(0), "Seed of the Poisson-disk sampling.");
      prm.declare_entry("Layers", "2", Integer(1, 2),
                        "1: a thin sheet (one surface); 2: a thick sheet of two surfaces offset "
                        "by -/+ Thickness/2 along the normal, joined by vertical and diagonal springs.");
      prm.declare_entry("Thickness", "0.1", Double(0., big), "Sheet thickness (two layers).");
      prm.declare_entry("Diagonal springs", "true", Bool(),
                        "Two-layer sheets: two cross-layer springs per in-plane edge (shear stiffness).");
      LatticeSourceRegistry::declare_all_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Springs");
      prm.declare_entry("In-plane stiffness", "1", Double(0., big), "k of the in-plane springs.");
      prm.declare_entry("Vertical stiffness", "1", Double(0., big), "k of the through-thickness springs.");
      prm.declare_entry("Diagonal stiffness", "1", Double(0., big), "k of the cross-layer diagonal springs.");
      prm.leave_subsection();

      prm.enter_subsection("Spontaneous deformation");
      prm.declare_entry("Pattern", "principal stretches",
                        Selection(DeformationPatternRegistry::names_pattern()),
                        "How the principal stretches (lp, ln, lt) of lambda = lp p p + ln n* n* + "
                        "lt t t are given." + DeformationPatternRegistry::documentation());
      prm.declare_entry("Director", "radial", Selection("radial|azimuthal|expression"),
                        "The tangent director p: 'radial' points away from the symmetry axis (for "
                        "caps: along the meridian), 'azimuthal' is t x radial, 'expression' is "
                        "'Director field' projected onto the tangent plane.");
      prm.declare_entry("Director field", "1; 0; 0", dealii::Patterns::List(dealii::Patterns::Anything(), 3, 3, ";"),
                        "Three expressions (separated by ';') of the director's x, y, z components "
                        "(variables as for the stretches).");
      prm.declare_entry("Function constants", "", dealii::Patterns::Anything(),
                        "Constants for all expressions, e.g. 's0=2, r0=1'.");
      DeformationPatternRegistry::declare_all_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Initial shape");
      prm.declare_entry("Normal displacement", "0", dealii::Patterns::Anything(),
                        "Displacement of every node along the reference normal before relaxing "
                        "(breaks the up/down symmetry of flat sheets), an expression of x, y, z, r, "
                        "theta, s, layer.");
      prm.declare_entry("Random amplitude", "0", Double(0.),
                        "Adds |N(0, amplitude)| along the normal to each node (seeded; TopoSPAM uses 0.001).");
      prm.declare_entry("Seed", "1", Integer(0), "Seed of the random displacement.");
      prm.leave_subsection();

      prm.enter_subsection("Relaxer");
      prm.declare_entry("Method", "lbfgs", Selection(RelaxerRegistry::names_pattern()),
                        "The minimiser." + RelaxerRegistry::documentation());
      prm.declare_entry("Maximum iterations", "100000", Integer(1), "Iteration cap (per stage).");
      prm.declare_entry("Force tolerance", "1e-8", Double(0.),
                        "Converged when the largest nodal force |dE/dx_i| is at most this.");
      prm.declare_entry("Relative energy tolerance", "0", Double(0.),
                        "Also converged when |E_k - E_k-1| <= this |E_k| (0: off).");
      prm.declare_entry("Pin rigid modes", "true", Bool(),
                        "Remove the 3 translations and 3 rotations from every update.");
      RelaxerRegistry::declare_all_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Intrinsic viscosity");
      prm.declare_entry("Relaxation time", "0", Double(0.),
                        "tau of rest-length remodelling dl0/dt = (l - l0)/tau between force-balanced "
                        "stages (0: purely elastic springs, one stage).");
      prm.declare_entry("Time step", "0.1", Double(0., big), "Time between stages.");
      prm.declare_entry("End time", "1", Double(0.), "Time of the last stage.");
      prm.leave_subsection();

      prm.enter_subsection("Output");
      prm.declare_entry("Frame interval", "0", Integer(0),
                        "Write the lattice every this many relaxer iterations into relaxation.pvd "
                        "(0: the initial and final states only). Frame times are physical times "
                        "for the overdamped relaxer (k dt), iteration numbers for the minimisers "
                        "and stage times with intrinsic viscosity.");
      prm.declare_entry("Convergence plot", "true", Bool(),
                        "Draw convergence.png from convergence.csv (needs /usr/bin/python3 with matplotlib).");
      prm.leave_subsection();

      // "Every steps" counts relaxer iterations over all stages.
      CheckpointParameters::declare_parameters(prm, may_change_on_restart);
    }
    prm.leave_subsection();
  }

  void
  SpringLatticeModel::parse_parameters(dealii::ParameterHandler &prm)
  {
    if (dimension != 3)
      throw InputError("Dimension", "the spring lattice lives in 3D: set Dimension = 3");
    const std::string root = "Spring lattice/";
    prm.enter_subsection("Spring lattice");

    prm.enter_subsection("Lattice");
    shape             = prm.get("Shape");
    options.placement = prm.get("Node placement");
    options.spacing   = prm.get_double("Spacing");
    options.seed      = prm.get_integer("Seed");
    options.layers    = prm.get_integer("Layers");
    options.thickness = prm.get_double("Thickness");
    options.diagonals = prm.get_bool("Diagonal springs");
    if (!(options.spacing > 0.))
      throw InputError(root + "Lattice/Spacing", "must be positive");
    if (options.layers == 2 && !(options.thickness > 0.))
      throw InputError(root + "Lattice/Thickness", "a two-layer sheet needs a positive thickness");
    source = LatticeSourceRegistry::create(shape);
    source->parse_parameters(prm);
    prm.leave_subsection();

    prm.enter_subsection("Springs");
    options.stiffness.in_plane = prm.get_double("In-plane stiffness");
    options.stiffness.vertical = prm.get_double("Vertical stiffness");
    options.stiffness.diagonal = prm.get_double("Diagonal stiffness");
    prm.leave_subsection();

    prm.enter_subsection("Spontaneous deformation");
    constants = parse_constants(prm.get("Function constants"),
                                root + "Spontaneous deformation/Function constants");
    const std::string d = prm.get("Director");
    director = d == "radial" ? Director::radial : d == "azimuthal" ? Director::azimuthal : Director::expression;
    director_field.clear();
    {
      const auto parts = dealii::Utilities::split_string_list(prm.get("Director field"), ';');
      for (const auto &p : parts)
        director_field.emplace_back(p, constants, root + "Spontaneous deformation/Director field");
    }
    pattern = DeformationPatternRegistry::create(prm.get("Pattern"));
    pattern->parse_parameters(prm, constants);
    prm.leave_subsection();

    prm.enter_subsection("Initial shape");
    normal_displacement = std::make_unique<Expression>(prm.get("Normal displacement"), constants,
                                                       root + "Initial shape/Normal displacement");
    random_amplitude = prm.get_double("Random amplitude");
    random_seed      = prm.get_integer("Seed");
    prm.leave_subsection();

    prm.enter_subsection("Relaxer");
    relaxer_name          = prm.get("Method");
    rules.max_iterations  = prm.get_integer("Maximum iterations");
    rules.force_tolerance = prm.get_double("Force tolerance");
    rules.energy_tolerance = prm.get_double("Relative energy tolerance");
    pin_rigid_modes       = prm.get_bool("Pin rigid modes");
    relaxer_              = RelaxerRegistry::create(relaxer_name);
    relaxer_->parse_parameters(prm);
    prm.leave_subsection();

    prm.enter_subsection("Intrinsic viscosity");
    relaxation_time = prm.get_double("Relaxation time");
    stage_time_step = prm.get_double("Time step");
    end_time        = prm.get_double("End time");
    if (relaxation_time > 0. && !(stage_time_step > 0.))
      throw InputError(root + "Intrinsic viscosity/Time step", "must be positive");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    frame_interval   = prm.get_integer("Frame interval");
    convergence_plot = prm.get_bool("Convergence plot");
    prm.leave_subsection();
    checkpoint_parameters.parse_parameters(prm);

    prm.leave_subsection();

    fingerprint = parameter_fingerprint(prm, {"Model", "Dimension", root},
                                        {root + "Relaxer/Maximum iterations", root + "Output/", root + "Checkpoint/"});
    resume_from = checkpoint::resume_point(prm.get("Output directory"), checkpoint_parameters.resume, fingerprint,
                                           root + "Checkpoint/Resume", may_change_on_restart);

    // Build the lattice now: a pattern with non-positive stretches somewhere
    // on it is an input error, to be reported before anything is written.
    try
      {
        lattice = build_lattice();
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw InputError(root + "Lattice/Shape", std::string("cannot build the lattice: ") + e.what());
      }
    deformation = apply_spontaneous_deformation(lattice);
  }

  Lattice
  SpringLatticeModel::build_lattice() const
  {
    return source->create(options);
  }

  SpringLatticeModel::Deformation
  SpringLatticeModel::apply_spontaneous_deformation(Lattice &lattice) const
  {
    Deformation d;
    d.coordinates = node_coordinates(lattice);
    d.frames = node_frames(lattice, d.coordinates, director,
                           {&director_field[0], &director_field[1], &director_field[2]});
    d.lambda = spontaneous_deformation(d.frames, *pattern, d.coordinates);
    for (const auto &c : d.coordinates)
      d.stretches.push_back(pattern->stretches(c));
    for (std::size_t i = 0; i < d.stretches.size(); ++i)
      for (double l : d.stretches[i])
        if (!(l > 0.) || !std::isfinite(l))
          throw InputError("Spring lattice/Spontaneous deformation/Pattern",
                           "the stretches must be positive; at node " + std::to_string(i) +
                             " (x = " + std::to_string(d.coordinates[i].x) +
                             ", y = " + std::to_string(d.coordinates[i].y) + ") they are " +
                             std::to_string(d.stretches[i][0]) + ", " + std::to_string(d.stretches[i][1]) +
                             ", " + std::to_string(d.stretches[i][2]));
    if (!lattice.has_rest_lengths)
      set_rest_lengths(lattice, d.lambda);
    return d;
  }

  std::vector<Vec3>
  SpringLatticeModel::initial_positions(const Lattice &lattice) const
  {
    const auto                       c = node_coordinates(lattice);
    std::vector<Vec3>                x = lattice.reference;
    std::mt19937                     rng(random_seed);
    std::normal_distribution<double> noise(0., random_amplitude > 0. ? random_amplitude : 1.);
    for (unsigned int i = 0; i < x.size(); ++i)
      {
        double w = (*normal_displacement)(c[i]);
        if (random_amplitude > 0.)
          w += std::abs(noise(rng));
        x[i] += w * lattice.normal[i];
      }
    return x;
  }
} // namespace topofem::spring_lattice
