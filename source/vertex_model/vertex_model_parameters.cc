// Declaration and checking of the vertex model's parameters, and the initial
// tissue (built here so that a bad input file is reported before anything is
// written).

#include <deal.II/lac/vector.h>

#include <topofem/core/input_error.h>
#include <topofem/vertex_model/initial_tissue.h>
#include <topofem/vertex_model/vertex_model.h>
#include <topofem/core/input_file.h>

#include <cmath>
#include <sstream>

namespace topofem::vertex_model
{
  namespace
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    const std::string section = "Vertex model";
    const std::string may_change_on_resume =
      "the end time, 'Output/Write frames', 'Output/Plots', 'Output/Write checkpoint' and the checkpoint settings";

    // A relative path is looked up in the working directory, then in the
    // TopoFEM source directory (so that shipped scenes work from anywhere).
    std::filesystem::path
    find_file(const std::string &name)
    {
      const std::filesystem::path p(name);
      if (p.is_absolute() || path_exists(p))
        return p;
      const std::filesystem::path in_source = std::filesystem::path(TOPOFEM_SOURCE_DIR) / p;
      return path_exists(in_source) ? in_source : p;
    }
  } // namespace

  void
  VertexModel::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.declare_entry("Run mode", "dynamics", Selection("dynamics|relaxation"),
                      "'dynamics': integrate the active overdamped dynamics in time. "
                      "'relaxation': minimise the work function W of the passive tissue by "
                      "gradient descent with a backtracking line search (no activity, no T1).");

    prm.enter_subsection("Initial tissue");
    prm.declare_entry("Source", "generated", Selection("TopoSPAM file|mesh file|generated|regular polygon|checkpoint"),
                      "Where the initial cell network comes from. 'TopoSPAM file': TopoSPAM's "
                      "text format (number of cells; per cell its vertex count and one 'x y z' "
                      "line per vertex). 'mesh file': a polygon surface mesh read by CGAL (OFF, "
                      "OBJ, PLY, STL, VTP) or a gmsh .msh (ASCII 2.2/4.1, triangles and quadrangles); its faces are the cells, or with 'Dual of mesh' its "
                      "dual. 'generated': the spherical Voronoi tissue of 'Number of cells' "
                      "points. 'regular polygon': a single flat regular cell (open tissue; use "
                      "with 'Sphere constraint = false'). 'checkpoint': continue a run from the "
                      "checkpoint.txt it wrote (tissue, polarity, time, noise state; 'End time' is "
                      "absolute). Closed tissues other than checkpoints are centred and put on the "
                      "sphere of radius R = sqrt(Nc A0 / (4 pi)).");
    prm.declare_entry("File name", "", dealii::Patterns::Anything(),
                      "The input file for 'TopoSPAM file', 'mesh file' and 'checkpoint'. A relative name is "
                      "looked up in the working directory, then in the TopoFEM source directory.");
    prm.declare_entry("Merge tolerance", "1e-10", Double(0),
                      "TopoSPAM files list each junction once per cell: junctions closer than "
                      "this (in the file's units) are merged.");
    prm.declare_entry("Dual of mesh", "false", Bool(),
                      "For 'mesh file': use the dual of the (triangle) mesh as the tissue.");
    prm.declare_entry("Number of cells", "200", Integer(4),
                      "For 'generated': the number of cells Nc.");
    prm.declare_entry("Point distribution", "random", Selection("random|Fibonacci|repulsion"),
                      "For 'generated': the cell centres; 'random' uniform (seeded), "
                      "'Fibonacci' the golden-angle spiral, 'repulsion' random then relaxed by "
                      "200 steps of Coulomb repulsion.");
    prm.declare_entry("Seed", "1", Integer(0), "For 'generated': seed of the random points.");
    prm.declare_entry("Polygon sides", "6", Integer(3), "For 'regular polygon': number of sides.");
    prm.declare_entry("Relax before the run", "false", Bool(),
                      "Relax the passive tissue (gradient descent on W with T1 transitions, the "
                      "'Relaxation' settings) before the dynamics start; TopoSPAM's organoid frames "
                      "start from such a relaxed tissue.");
    prm.declare_entry("Area ratio", "1", Double(0),
                      "For 'regular polygon': the initial area in units of the preferred area A0 "
                      "(must be > 0).");
    prm.leave_subsection();

    prm.enter_subsection("Mechanics");
    prm.declare_entry("Area stiffness", "1", Double(0), "K in W = sum K/2 (A - A0)^2 + ...");
    prm.declare_entry("Preferred area", "1", Double(0), "A0 (> 0); also sets the sphere radius.");
    prm.declare_entry("Bond tension", "0.2", Double(),
                      "Lambda, tension per bond: W contains Lambda sum_bonds l_b. TopoSPAM's "
                      "'bond_Tension' b corresponds to Lambda = 2 b (its forces use 2 b).");
    prm.declare_entry("Perimeter stiffness", "0", Double(0), "Gamma in W = ... + Gamma/2 L^2.");
    prm.declare_entry("Cell area", "fan", Selection("fan|polygon"),
                      "How A is measured. 'fan': sum of the unsigned fan triangles about the "
                      "junction mean (cells must stay star-shaped about it). 'polygon': the length "
                      "of the vector area, the shoelace area (non-convex cells allowed; W stays "
                      "smooth, which a relaxation of a soft tissue, p0 near 3.8, needs). Equal for "
                      "planar star-shaped cells.");
    prm.declare_entry("Friction", "1", Double(0), "xi in xi v = f - dW/dX (> 0).");
    prm.declare_entry("Sphere constraint", "true", Bool(),
                      "Keep the junctions on the sphere of radius R (a normal force removes the "
                      "normal part of the force). If false, junctions move freely; a lumen term "
                      "can hold the volume.");
    prm.declare_entry("Lumen stiffness", "0", Double(0),
                      "K_V in W = ... + K_V/2 (V - V0)^2, V the enclosed volume and V0 its "
                      "initial value; only without the sphere constraint.");
    prm.leave_subsection();

    prm.enter_subsection("Activity");
    prm.declare_entry("Traction", "0", Double(), "F: traction f_m = F sum_{cells a at m} d_a / M_a.");
    prm.declare_entry("Traction direction", "polarity", Selection("polarity|velocity|elongation"),
                      "d_a: the cell's polarity p_a (default); the direction of the cell's own "
                      "velocity (taken from the previous force evaluation); or the long axis of "
                      "the cell's shape oriented along p_a.");
    prm.leave_subsection();

    prm.enter_subsection("Polarity");
    prm.declare_entry("Dynamic", "true", Bool(),
                      "If false, the polarity stays as initialised (prescribed); if true it "
                      "co-rotates with its cell, aligns and diffuses.");
    prm.declare_entry("Initial polarity", "random", Selection("random|axisymmetric|expression"),
                      "'random': uniform angle in each cell's tangent plane (seeded). "
                      "'axisymmetric': p = cos(a0) e_phi + sin(a0) e_theta about 'Axis'. "
                      "'expression': the vector 'Expression' of x, y, z, projected on the "
                      "tangent plane and normalised.");
    prm.declare_entry("Axis", "0, 0, 1", dealii::Patterns::List(Double(), 3, 3, ","),
                      "Axis of the axisymmetric initial polarity (need not be normalised).");
    prm.declare_entry("Angle a0 in units of pi", "0", Double(),
                      "a0 / pi for the axisymmetric polarity (TopoSPAM's P0_a0_by_PI).");
    prm.declare_entry("Expression", "-y; x; 0", dealii::Patterns::Anything(),
                      "Three components separated by ';', functions of x, y, z (deal.II "
                      "function parser syntax), for 'expression'.");
    prm.declare_entry("Alignment rate", "0", Double(0), "gamma_p: alignment with the neighbours' mean polarity.");
    prm.declare_entry("Velocity alignment rate", "0", Double(0), "nu_v: alignment with the cell's own velocity.");
    prm.declare_entry("Rotational diffusion", "0", Double(0), "Dr: rotational noise sqrt(2 Dr) eta.");
    prm.declare_entry("Seed", "1", Integer(0),
                      "Seed of the random initial polarity and of the noise: the same seed gives "
                      "the same trajectory.");
    prm.declare_entry("Noise off time", "-1", Double(),
                      "The noise stops at this time (negative: never).");
    prm.leave_subsection();

    prm.enter_subsection("T1 transitions");
    prm.declare_entry("Enable", "true", Bool(), "Perform T1 transitions on short bonds.");
    prm.declare_entry("Cutoff length", "0.04", Double(0), "Bonds shorter than this are exchanged.");
    prm.declare_entry("Opening length", "0.045", Double(0),
                      "Length of the new bond; must exceed the cutoff.");
    prm.leave_subsection();

    prm.enter_subsection("T2 transitions");
    prm.declare_entry("Enable", "true", Bool(),
                      "Remove three-sided cells smaller than the area threshold, merging their "
                      "junctions into one (extrusion; the neighbours lose a side).");
    prm.declare_entry("Area threshold", "0.01", Double(0), "Triangles with a smaller area are removed.");
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    prm.declare_entry("Integrator", "explicit Euler", Selection("explicit Euler|Dormand-Prince|Rosenbrock"),
                      "'explicit Euler': fixed 'Time step' (TopoSPAM's scheme). 'Dormand-Prince': "
                      "adaptive 5(4) Runge–Kutta with error control ('Tolerance'), starting "
                      "from 'Time step'. 'Rosenbrock': adaptive linearly implicit ROS2 (second "
                      "order, error control by 'Tolerance'): the stiff passive forces are implicit "
                      "(Gauss-Newton Hessian of W, sparse Cholesky), traction and polarity explicit; "
                      "steps far beyond the explicit stability limit.");
    prm.declare_entry("Time step", "0.2", Double(0), "Fixed (Euler) or initial (adaptive) step (> 0).");
    prm.declare_entry("End time", "200", Double(0), "The run stops at this time.");
    prm.declare_entry("Tolerance", "1e-6", Double(0),
                      "Adaptive integrator: error per step, relative to sqrt(A0) for positions and "
                      "absolute for the polarity (> 0).");
    prm.declare_entry("Maximum time step", "5", Double(0), "Adaptive integrator: upper bound of the step.");
    prm.declare_entry("Minimum time step", "1e-8", Double(0),
                      "Adaptive integrator: lower bound; a step at this size is accepted whatever its error.");
    prm.declare_entry("Interpolate frames", "false", Bool(),
                      "Adaptive integrators: do not shorten steps to land on frame times; a frame "
                      "inside a step is the integrator's dense output there (quadratic in the "
                      "step, second order, projected on the constraints). Without it the frame "
                      "interval caps the step. Noise, T1 and T2 act at the steps only.");
    prm.declare_entry("Rotating frame", "true", Bool(),
                      "Rosenbrock: take each step in the frame turning at the tissue's "
                      "least-squares angular velocity at the step's start, and turn the result "
                      "back exactly. A rigid rotation then costs neither accuracy nor step size; "
                      "the step follows the deformation and the polarity only. Still second order.");
    prm.leave_subsection();

    prm.enter_subsection("Relaxation");
    prm.declare_entry("Method", "gradient descent", Selection("gradient descent|L-BFGS"),
                      "Descent direction of the passive relaxation: -grad W, or the limited-memory "
                      "quasi-Newton (L-BFGS, 10 pairs) direction; both with an Armijo line search "
                      "that never lets W rise or a cell fold. L-BFGS needs far fewer iterations.");
    prm.declare_entry("Maximum iterations", "100000", Integer(1), "Descent iterations at most.");
    prm.declare_entry("Gradient tolerance", "1e-9", Double(0), "Stop when max_m |dW/dX_m| is below.");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Frame interval", "2", Double(0),
                      "Model time between frames and statistics rows (0: after every step; in "
                      "relaxation mode, a row every 100 iterations).");
    prm.declare_entry("Write frames", "true", Bool(),
                      "Write a .vtp file per frame (frames/) and the index tissue.pvd.");
    prm.declare_entry("Write checkpoint", "true", Bool(),
                      "At the end of a dynamics run, write checkpoint.txt, from which "
                      "'Initial tissue/Source = checkpoint' continues the run exactly.");
    prm.declare_entry("Plots", "true", Bool(),
                      "At the end, plot Omega(t), rotational order, T1 rate, energy and mean shape "
                      "index into statistics.png (needs /usr/bin/python3 with matplotlib; the "
                      "script is left as plot_statistics.py).");
    prm.leave_subsection();
    CheckpointParameters::declare_parameters(prm, may_change_on_resume);
    prm.leave_subsection();
  }

  void
  VertexModel::parse_parameters(dealii::ParameterHandler &prm)
  {
    if (prm.get_integer("Dimension") != 3)
      throw InputError("Dimension", "the vertex model lives on a surface in 3D space: set Dimension = 3");
    Parameters &p = params;
    prm.enter_subsection(section);
    p.mode = prm.get("Run mode") == "relaxation" ? RunMode::relaxation : RunMode::dynamics;

    prm.enter_subsection("Mechanics");
    p.mechanics.area_stiffness      = prm.get_double("Area stiffness");
    p.mechanics.preferred_area      = prm.get_double("Preferred area");
    p.mechanics.bond_tension        = prm.get_double("Bond tension");
    p.mechanics.perimeter_stiffness = prm.get_double("Perimeter stiffness");
    p.mechanics.cell_area = prm.get("Cell area") == "polygon" ? CellArea::polygon : CellArea::fan;
    p.mechanics.lumen_stiffness     = prm.get_double("Lumen stiffness");
    p.active.friction               = prm.get_double("Friction");
    p.active.sphere_constraint      = prm.get_bool("Sphere constraint");
    const std::string mech          = section + "/Mechanics/";
    if (p.mechanics.preferred_area <= 0)
      throw InputError(mech + "Preferred area", "must be > 0");
    if (p.active.friction <= 0)
      throw InputError(mech + "Friction", "must be > 0");
    if (p.active.sphere_constraint && p.mechanics.lumen_stiffness > 0)
      throw InputError(mech + "Lumen stiffness",
                       "a lumen term needs 'Sphere constraint = false' (on the sphere the volume is fixed)");
    prm.leave_subsection();

    prm.enter_subsection("Activity");
    p.active.traction = prm.get_double("Traction");
    const std::string coupling = prm.get("Traction direction");
    p.active.coupling = coupling == "velocity"   ? TractionCoupling::velocity :
                        coupling == "elongation" ? TractionCoupling::elongation :
                                                   TractionCoupling::polarity;
    prm.leave_subsection();

    prm.enter_subsection("Polarity");
    p.active.dynamic_polarity = prm.get_bool("Dynamic");
    const std::string initial = prm.get("Initial polarity");
    p.initial_polarity        = initial == "axisymmetric" ? InitialPolarity::axisymmetric :
                                initial == "expression"   ? InitialPolarity::expression :
                                                            InitialPolarity::random;
    {
      const auto axis = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get("Axis"), ','));
      p.axis = normalized(Vec3{axis[0], axis[1], axis[2]});
      if (norm(p.axis) == 0)
        throw InputError(section + "/Polarity/Axis", "the axis must not be zero");
    }
    p.a0 = M_PI * prm.get_double("Angle a0 in units of pi");
    if (p.initial_polarity == InitialPolarity::expression)
      {
        polarity_expression = std::make_unique<dealii::FunctionParser<3>>(3);
        try
          {
            polarity_expression->initialize("x,y,z", prm.get("Expression"), {});
          }
        catch (const std::exception &e)
          {
            throw InputError(section + "/Polarity/Expression",
                             "cannot parse three components 'px; py; pz' of x, y, z: " +
                               std::string(e.what()).substr(0, 300));
          }
      }
    p.active.alignment_rate          = prm.get_double("Alignment rate");
    p.active.velocity_alignment_rate = prm.get_double("Velocity alignment rate");
    p.active.rotational_diffusion    = prm.get_double("Rotational diffusion");
    p.seed                           = prm.get_integer("Seed");
    p.noise_off_time                 = prm.get_double("Noise off time");
    prm.leave_subsection();

    prm.enter_subsection("T1 transitions");
    p.t1_enabled = prm.get_bool("Enable");
    p.t1.cutoff  = prm.get_double("Cutoff length");
    p.t1.opening = prm.get_double("Opening length");
    p.t1.cell_area = p.mechanics.cell_area;
    if (p.t1_enabled && p.t1.opening <= p.t1.cutoff)
      throw InputError(section + "/T1 transitions/Opening length",
                       "must exceed the cutoff length (" + prm.get("Cutoff length") +
                         "), or the new bond would be exchanged again at once");
    prm.leave_subsection();

    prm.enter_subsection("T2 transitions");
    p.t2_enabled       = prm.get_bool("Enable");
    p.t2.area_threshold = prm.get_double("Area threshold");
    prm.leave_subsection();

    prm.enter_subsection("Time stepping");
    p.integrator = prm.get("Integrator") == "Dormand-Prince" ? IntegratorKind::dormand_prince :
                   prm.get("Integrator") == "Rosenbrock"     ? IntegratorKind::rosenbrock :
                                                               IntegratorKind::explicit_euler;
    p.time_step  = prm.get_double("Time step");
    p.end_time   = prm.get_double("End time");
    p.tolerance  = prm.get_double("Tolerance");
    p.dt_max     = prm.get_double("Maximum time step");
    p.dt_min     = prm.get_double("Minimum time step");
    p.interpolate_frames = prm.get_bool("Interpolate frames");
    p.rotating_frame     = prm.get_bool("Rotating frame");
    const std::string ts = section + "/Time stepping/";
    if (p.time_step <= 0)
      throw InputError(ts + "Time step", "must be > 0");
    if (p.tolerance <= 0)
      throw InputError(ts + "Tolerance", "must be > 0");
    if (p.dt_min <= 0 || p.dt_min > p.dt_max)
      throw InputError(ts + "Minimum time step", "must be > 0 and at most the maximum time step");
    prm.leave_subsection();

    prm.enter_subsection("Relaxation");
    p.relaxation.method = prm.get("Method") == "L-BFGS" ? RelaxationMethod::lbfgs : RelaxationMethod::gradient_descent;
    p.relaxation.max_iterations     = prm.get_integer("Maximum iterations");
    p.relaxation.gradient_tolerance = prm.get_double("Gradient tolerance");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    p.frame_interval = prm.get_double("Frame interval");
    p.write_frames   = prm.get_bool("Write frames");
    p.plots          = prm.get_bool("Plots");
    p.write_checkpoint = prm.get_bool("Write checkpoint");
    prm.leave_subsection();
    p.checkpoint.parse_parameters(prm);
    if (p.mode == RunMode::relaxation &&
        (p.checkpoint.enabled() || p.checkpoint.resume != CheckpointParameters::Resume::never))
      throw InputError(section + "/Checkpoint/Every steps",
                       "checkpoints are for the dynamics (Run mode = dynamics); a relaxation is repeated instead");

    // The initial tissue.
    prm.enter_subsection("Initial tissue");
    const std::string source = prm.get("Source");
    p.initial_relaxation     = prm.get_bool("Relax before the run");
    const std::string where  = section + "/Initial tissue/";
    try
      {
        if (source == "TopoSPAM file" || source == "mesh file" || source == "checkpoint")
          {
            if (prm.get("File name").empty())
              throw InputError(where + "File name", "a file name is needed for the source '" + source + "'");
            const std::filesystem::path file = find_file(prm.get("File name"));
            if (!path_exists(file))
              throw InputError(where + "File name", "the file '" + prm.get("File name") +
                                                      "' does not exist (looked in the working directory and in " +
                                                      TOPOFEM_SOURCE_DIR ")");
            if (source == "checkpoint")
              {
                restart = read_checkpoint(file);
                tissue  = restart->tissue;
                if (p.mode == RunMode::relaxation)
                  throw InputError(section + "/Run mode", "a checkpoint restarts the dynamics, not a relaxation");
              }
            else
              tissue = source == "TopoSPAM file" ?
                         read_topospam_tissue(file, prm.get_double("Merge tolerance"), &input_warnings) :
                         read_mesh_tissue(file, prm.get_bool("Dual of mesh"));
          }
        else if (source == "generated")
          {
            const std::string d = prm.get("Point distribution");
            tissue              = voronoi_tissue(sphere_points(
              prm.get_integer("Number of cells"),
              d == "Fibonacci" ? PointDistribution::fibonacci :
              d == "repulsion" ? PointDistribution::repulsion :
                                              PointDistribution::random,
              prm.get_integer("Seed")));
          }
        else
          {
            const unsigned int n     = prm.get_integer("Polygon sides");
            const double       ratio = prm.get_double("Area ratio");
            if (ratio <= 0)
              throw InputError(where + "Area ratio", "must be > 0");
            const double area = ratio * p.mechanics.preferred_area;
            tissue = regular_polygon_tissue(n, std::sqrt(4 * area * std::tan(M_PI / n) / n));
          }
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw InputError(where + (source == "generated" ? "Number of cells" : source == "regular polygon" ? "Polygon sides" : "File name"),
                         e.what());
      }
    prm.leave_subsection();

    const unsigned int nc = tissue.n_cells();
    if (tissue.is_closed())
      {
        const double R = std::sqrt(nc * p.mechanics.preferred_area / (4 * M_PI));
        p.active.sphere_radius = R;
        if (p.active.sphere_constraint && !restart)
          tissue.place_on_sphere(R);
        else if (!restart)
          {
            // Scale about the centroid to a total area of Nc A0 (keep the shape).
            std::vector<Vec3> x = tissue.positions();
            CellGeometry      g;
            compute_geometry(tissue.network(), x, g, p.mechanics.cell_area);
            double total = 0;
            Vec3   mean;
            for (double a : g.area)
              total += a;
            for (const Vec3 &q : x)
              mean += q;
            mean *= 1.0 / x.size();
            const double s = std::sqrt(nc * p.mechanics.preferred_area / total);
            for (Vec3 &q : x)
              q = s * (q - mean);
            tissue.set_positions(x);
          }
      }
    else if (p.active.sphere_constraint)
      throw InputError(section + "/Mechanics/Sphere constraint",
                       "the initial tissue is open (it has a border), so it cannot be put on a "
                       "sphere: set 'Sphere constraint = false'");
    {
      CellGeometry g;
      compute_geometry(tissue.network(), tissue.positions(), g);
      p.mechanics.lumen_volume = g.volume;
    }
    const std::string problem = tissue.check_invariants();
    if (!problem.empty())
      throw InputError(where + "Source", "the initial tissue is not valid: " + problem);
    p.relaxation.sphere_radius = p.active.sphere_constraint ? p.active.sphere_radius : 0.;
    p.relaxation.t2_area       = p.t2_enabled ? p.t2.area_threshold : 0.;
    prm.leave_subsection();

    // What a resumed run may change: the end, the output files and the checkpoint
    // settings; not the frame interval (explicit steps are cut at frame times).
    p.fingerprint = parameter_fingerprint(prm, {"Model", "Dimension", section + "/"},
                                          {section + "/Time stepping/End time", section + "/Output/Write frames",
                                           section + "/Output/Plots", section + "/Output/Write checkpoint",
                                           section + "/Checkpoint/"});
    const std::string resume_entry = section + "/Checkpoint/Resume";
    if (p.checkpoint.resume != CheckpointParameters::Resume::never)
      resume_from = checkpoint::resume_point(prm.get("Output directory"), p.checkpoint.resume, p.fingerprint,
                                             resume_entry, may_change_on_resume);
    if (resume_from)
      {
        try
          {
            restart = read_checkpoint(*resume_from / "state.txt");
          }
        catch (const std::runtime_error &e)
          {
            throw InputError(resume_entry, e.what());
          }
        const std::string problem = restart->tissue.check_invariants();
        if (!problem.empty())
          throw InputError(resume_entry, "the tissue of the checkpoint " + resume_from->string() + " is not valid: " + problem);
        if (!restart->state.loop)
          throw InputError(resume_entry, "the checkpoint " + resume_from->string() + " holds no time-loop state");
        tissue = restart->tissue;
      }
  }

  std::vector<Vec3>
  VertexModel::initial_polarity(const std::vector<Vec3> &x) const
  {
    const Network     net = tissue.network();
    CellGeometry      g;
    compute_geometry(net, x, g);
    Dynamics          d(params.mechanics, params.active);
    std::vector<Vec3> p(net.n_cells);
    std::mt19937_64   rng(params.seed);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI);
    for (unsigned int a = 0; a < net.n_cells; ++a)
      {
        const Vec3 n      = d.cell_normal(g, a);
        const Vec3 &c     = g.centre[a];
        const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        const Vec3 t1 = normalized(cross(n, helper)), t2 = cross(n, t1);
        switch (params.initial_polarity)
          {
            case InitialPolarity::random:
              {
                const double phi = angle(rng);
                p[a]             = std::cos(phi) * t1 + std::sin(phi) * t2;
                break;
              }
            case InitialPolarity::axisymmetric:
              {
                const Vec3 e_phi   = normalized(cross(params.axis, n));
                const Vec3 e_theta = cross(e_phi, n);
                p[a]               = std::cos(params.a0) * e_phi + std::sin(params.a0) * e_theta;
                if (norm(e_phi) == 0) // a cell centred on the axis
                  p[a] = t1;
                break;
              }
            case InitialPolarity::expression:
              {
                dealii::Vector<double> value(3);
                polarity_expression->vector_value(dealii::Point<3>(c.x, c.y, c.z), value);
                p[a] = normalized(tangential(Vec3{value[0], value[1], value[2]}, n));
                if (norm(p[a]) == 0)
                  p[a] = t1;
                break;
              }
          }
      }
    return p;
  }
} // namespace topofem::vertex_model
