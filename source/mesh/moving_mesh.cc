#include <deal.II/base/parameter_handler.h>

#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>
#include <topofem/mesh/moving_mesh.h>

#include <sstream>

namespace topofem
{
  void
  MovingMeshParameters::declare_parameters(dealii::ParameterHandler &prm, const bool with_time_stepping)
  {
    using dealii::Patterns::Anything;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    prm.enter_subsection("Moving mesh");
    prm.declare_entry("Prescribed boundaries", "", Anything(),
                      "Boundary ids whose displacement is 'Boundary displacement'. With this or "
                      "'Free surfaces' non-empty the run is time-dependent on a moving mesh (ALE); "
                      "every other boundary stays fixed.");
    prm.declare_entry("Boundary displacement", "0; 0; 0", Anything(),
                      "Displacement d(X, t) of the prescribed boundaries, in terms of the reference "
                      "position X = (x, y, z) and t; the fluid velocity there is set under "
                      "'Boundary conditions' (for the mesh to follow the fluid, d_t d).");
    prm.declare_entry("Extension", "harmonic", dealii::Patterns::Selection("harmonic|linear elastic"),
                      "How the boundary displacement is extended inside, on the reference mesh: "
                      "'harmonic' (component-wise Laplace) or 'linear elastic' (div(2 eps(d)) + "
                      "grad div d = 0, Lame constants mu = lambda = 1), which keeps cells better shaped "
                      "under shear and rotation of the boundary.");
    prm.declare_entry("Free surfaces", "", Anything(),
                      "Boundary ids that move with the fluid (kinematic condition: each node moves "
                      "by dt v). They are traction-free apart from the surface tension.");
    prm.declare_entry("Surface tension", "0", Double(0),
                      "Surface tension sigma of the free surfaces: the traction -sigma kappa n, "
                      "semi-implicit (the surface at x + dt v).");
    prm.declare_entry("Initial displacement", "0; 0; 0", Anything(),
                      "Displacement of the free surfaces at t = 0 from the mesh (expression of X), "
                      "e.g. a perturbed drop; the interior follows by extension.");
    if (with_time_stepping)
      {
        prm.declare_entry("End time", "1", Double(0), "Time at which the moving-mesh run ends.");
        prm.declare_entry("Time step", "0.01", Double(0), "Fixed step of the mesh motion.");
        prm.declare_entry("Output interval", "0", Double(0),
                          "Model time between two frames of the fields (0: every step); the last "
                          "step is always written.");
      }
    prm.declare_entry("Minimum Jacobian ratio", "0.1", Double(0, 1),
                      "The run stops (with the last valid state written) when det J of the moving "
                      "mesh falls below this fraction of the reference mesh's anywhere.");
    prm.declare_entry("Maximum distortion", "10", Double(1),
                      "The run stops (with the last valid state written) when the distortion of a "
                      "cell, the condition number of the deformation from the reference cell "
                      "(1: cells only moved, turned or scaled; the aspect ratio a square is "
                      "sheared or stretched to), exceeds this anywhere.");
    prm.declare_entry("Surface mode", "0", Integer(0),
                      "n > 0: the statistics record the free surface's mode n about the origin: "
                      "in 2D a_n, b_n of r(theta) = R + a_n cos(n theta) + b_n sin(n theta), in 3D "
                      "a_n of the axisymmetric r = R + a_n P_n(cos theta) about the z axis.");
    prm.leave_subsection();
  }

  void
  MovingMeshParameters::parse_parameters(dealii::ParameterHandler &prm, const std::string &enclosing,
                                         const unsigned int dimension, const bool with_time_stepping)
  {
    section = enclosing;
    prm.enter_subsection("Moving mesh");
    const std::string where = enclosing + "/Moving mesh/";
    prescribed.clear();
    free_surfaces.clear();
    for (const unsigned int id : parse_boundary_ids(where + "Prescribed boundaries", prm.get("Prescribed boundaries")))
      prescribed.insert(id);
    for (const unsigned int id : parse_boundary_ids(where + "Free surfaces", prm.get("Free surfaces")))
      {
        if (prescribed.count(id))
          throw InputError(where + "Free surfaces",
                           "boundary " + std::to_string(id) + " is also a prescribed boundary");
        free_surfaces.insert(id);
      }
    linear_elastic_extension = prm.get("Extension") == "linear elastic";
    boundary_displacement  = prm.get("Boundary displacement");
    initial_displacement   = prm.get("Initial displacement");
    for (const auto &[entry, text] : {std::make_pair("Boundary displacement", boundary_displacement),
                                      std::make_pair("Initial displacement", initial_displacement)})
      if (dimension == 2)
        parse_expression<2>(where + entry, first_components(text, 2), 2);
      else
        parse_expression<3>(where + entry, first_components(text, 3), 3);
    surface_tension        = prm.get_double("Surface tension");
    minimum_jacobian_ratio = prm.get_double("Minimum Jacobian ratio");
    maximum_distortion     = prm.get_double("Maximum distortion");
    surface_mode           = prm.get_integer("Surface mode");
    if (with_time_stepping)
      {
        end_time        = prm.get_double("End time");
        time_step       = prm.get_double("Time step");
        output_interval = prm.get_double("Output interval");
        if (enabled() && time_step <= 0)
          throw InputError(where + "Time step", "must be positive for a moving mesh");
      }
    prm.leave_subsection();
  }

  std::string
  MovingMeshParameters::degradation(const double jacobian_ratio, const double distortion) const
  {
    std::ostringstream why;
    const std::string  entry = section + "/Moving mesh/";
    if (!(jacobian_ratio >= minimum_jacobian_ratio))
      why << "det J fell to " << jacobian_ratio << " of the reference mesh's (" << entry
          << "Minimum Jacobian ratio = " << minimum_jacobian_ratio << ")";
    else if (!(distortion <= maximum_distortion))
      why << "a cell's distortion (the condition number of its deformation) rose to " << distortion << " ("
          << entry << "Maximum distortion = " << maximum_distortion << ")";
    return why.str();
  }

  std::string
  MovingMeshParameters::description() const
  {
    auto list = [](const std::set<dealii::types::boundary_id> &ids) {
      std::string text;
      for (const auto id : ids)
        text += (text.empty() ? "" : ", ") + std::to_string(id);
      return text.empty() ? std::string("none") : text;
    };
    std::string text = "prescribed boundaries " + list(prescribed) + ", free surfaces " + list(free_surfaces);
    if (surface_tension > 0 && !free_surfaces.empty())
      {
        std::ostringstream sigma;
        sigma << surface_tension;
        text += " with surface tension " + sigma.str() + " (semi-implicit)";
      }
    return text;
  }
} // namespace topofem
