#include <deal.II/base/mpi.h>

#include <topofem/compare/cell_statistics.h>
#include <topofem/compare/compare_model.h>
#include <topofem/compare/distributed_evaluation.h>
#include <topofem/compare/fem_snapshot.h>
#include <topofem/compare/metrics.h>
#include <topofem/compare/readers.h>
#include <topofem/core/input_error.h>
#include <topofem/core/input_file.h>
#include <topofem/core/run_context.h>
#include <topofem/core/scene_file.h>

#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <deal.II/base/patterns.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>

namespace topofem::compare
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Selection;

  namespace
  {
    const std::string section = "Compare";

    std::filesystem::path
    existing_file(const dealii::ParameterHandler &prm, const std::string &entry, const std::string &path)
    {
      return existing_input_file(path, prm.get(entry));
    }

    std::vector<std::string>
    split(const std::string &s, char separator)
    {
      std::vector<std::string> parts;
      std::string              part;
      std::istringstream       in(s);
      while (std::getline(in, part, separator))
        {
          part.erase(0, part.find_first_not_of(" \t"));
          part.erase(part.find_last_not_of(" \t") + 1);
          if (!part.empty())
            parts.push_back(part);
        }
      return parts;
    }

    // The whole text as a number, or nothing.
    std::optional<double>
    parse_number(const std::string &text)
    {
      std::size_t used = 0;
      double      x    = 0;
      try
        {
          x = std::stod(text, &used);
        }
      catch (const std::exception &)
        {
          return std::nullopt;
        }
      if (used == 0 || used != text.size())
        return std::nullopt;
      return x;
    }

    // The parameters of a scene run by the comparison: the same top level as
    // the front end's (Model, Dimension, Output directory) and every model.
    void
    declare_scene_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Model", "Stokes", Selection(ModelRegistry::names_pattern()), "");
      prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(2, 3), "");
      prm.declare_entry("Output directory", "output", dealii::Patterns::DirectoryName(), "");
      ModelRegistry::declare_all_parameters(prm);
    }

    // A meshfree field given as a sum 'a + b - c' (terms separated by ' + ' or
    // ' - ' with spaces, since names such as 04-Pressure contain '-') is added to
    // the frame under that name.
    void
    add_combined_field(ParticleData &frame, const std::string &spec)
    {
      static const std::regex sign(R"(\s+([+-])\s+)");
      if (!std::regex_search(spec, sign) || frame.fields.count(spec))
        return;
      PointField   sum;
      double       factor = 1;
      std::size_t  start  = 0;
      auto         add    = [&](const std::string &name) {
        const PointField &term = frame.field(name);
        if (sum.values.empty())
          sum = PointField{term.n_components, std::vector<double>(term.values.size(), 0.0)};
        if (term.n_components != sum.n_components)
          throw DataError(frame.source + ": '" + spec + "' adds fields with different numbers of components");
        for (std::size_t k = 0; k < sum.values.size(); ++k)
          sum.values[k] += factor * term.values[k];
      };
      for (auto it = std::sregex_iterator(spec.begin(), spec.end(), sign); it != std::sregex_iterator(); ++it)
        {
          add(spec.substr(start, it->position() - start));
          factor = (*it)[1] == "-" ? -1 : 1;
          start  = it->position() + it->length();
        }
      add(spec.substr(start));
      frame.fields[spec] = std::move(sum);
    }

    // A named point array for write_point_arrays: n_components values per point.
    struct PointArray
    {
      std::string                name;
      unsigned int               n_components;
      const std::vector<double> *values;
    };

    // Points with their arrays as binary VTK XML PolyData (for ParaView).
    void
    write_point_arrays(const std::filesystem::path       &file,
                       const std::vector<dealii::Point<3>> &points,
                       const std::vector<PointArray>     &arrays)
    {
      auto poly = vtkSmartPointer<vtkPolyData>::New();
      auto xyz  = vtkSmartPointer<vtkPoints>::New();
      xyz->SetDataTypeToDouble();
      for (const auto &x : points)
        xyz->InsertNextPoint(x[0], x[1], x[2]);
      poly->SetPoints(xyz);
      for (const PointArray &a : arrays)
        {
          auto array = vtkSmartPointer<vtkDoubleArray>::New();
          array->SetName(a.name.c_str());
          array->SetNumberOfComponents(a.n_components);
          for (std::size_t j = 0; j < points.size(); ++j)
            array->InsertNextTuple(&(*a.values)[j * a.n_components]);
          poly->GetPointData()->AddArray(array);
        }
      auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      writer->SetFileName(file.c_str());
      writer->SetInputData(poly);
      writer->SetDataModeToBinary();
      if (writer->Write() != 1)
        throw std::runtime_error("cannot write " + file.string());
    }

    struct FieldPair
    {
      std::string fem, meshfree;
      bool        up_to_constant = false, up_to_sign = false;
    };
  } // namespace

  void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.declare_entry("Mode", "fields", Selection("fields|cell statistics"),
                      "'fields': the FEM fields at the meshfree particles ('Fields'). 'cell statistics': two "
                      "vertex-model frames (cells as polygons of junctions: TopoSPAM's .json, TopoFEM's tissue "
                      ".vtp or its tissue.pvd at the meshfree time), compared by what both define whatever "
                      "their cell networks ('Cell statistics'); the FEM side is 'FEM/File' (any 'Source').");
    prm.enter_subsection("Cell statistics");
    prm.declare_entry("Statistics", "area, perimeter, shape index, neighbours, polarity order, rotational order, radius",
                      dealii::Patterns::MultipleSelection(
                        "area|perimeter|shape index|neighbours|polarity order|rotational order|radius|energy"),
                      "What to compare. Distributions over the cells (area, perimeter, shape index P/sqrt(A), "
                      "neighbours = sides): their quantile functions (relative L2 = 2-Wasserstein distance / rms, "
                      "max difference), with each frame's mean and std. Numbers of the frame (relative and "
                      "absolute difference): polarity order (mean p_a . p_b over bonds), rotational order "
                      "(|sum n_a x p_a| / Nc), radius (mean distance of the junctions from the fitted sphere's "
                      "centre), energy (the work function, 'Energy'). p is normalised (TopoSPAM's |p| = 1 is soft).");
    prm.declare_entry("Cell area", "fan", Selection("fan|polygon|spherical"),
                      "The cell area of 'area' and 'shape index': 'fan' (flat fan triangles about the junction "
                      "mean, TopoFEM's default), 'polygon' (length of the vector area), 'spherical' (the geodesic "
                      "polygon on the fitted sphere; the cells' areas sum to 4 pi R^2 exactly).");
    prm.declare_entry("Polarity field", "auto", Anything(),
                      "The cell field of the polarity in both frames; 'auto': cells_polarity (TopoSPAM) or "
                      "polarity (TopoFEM).");
    prm.declare_entry("Shapes", "none", Selection("none|cell centres by index|junctions by index"),
                      "Also compare the frames node by node as shapes, after the rigid motion (Kabsch) that best "
                      "maps the meshfree points onto the FEM ones: the cell centres (cells keep their index "
                      "through T1 transitions, so two runs from the same input file can be compared) or the "
                      "junctions (the same network, e.g. a frame and a moved copy). Reported as the row "
                      "'cell centres' / 'junctions' with the rotation and translation; difference.vtp.");
    prm.enter_subsection("Energy");
    prm.declare_entry("Area stiffness", "1", Double(0), "K of W = sum [K/2 (A - A0)^2 + Gamma/2 P^2] + Lambda sum l.");
    prm.declare_entry("Preferred area", "1", Double(0), "A0.");
    prm.declare_entry("Bond tension", "0", Double(), "Lambda (TopoSPAM's forces use 2 x its bond_Tension).");
    prm.declare_entry("Perimeter stiffness", "0", Double(0), "Gamma.");
    prm.declare_entry("Cell area", "fan", Selection("fan|polygon|spherical"),
                      "The area in W (TopoFEM's vertex model: fan, or polygon).");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.enter_subsection("Meshfree");
    prm.declare_entry("File", "", Anything(),
                      "The meshfree frame: VTK XML PolyData (.vtp, or .pvtp with its pieces; ASCII, "
                      "binary or appended; the points of a .vtu/.pvtu read the same way), OpenFPM CSV (.csv: x[0],x[1],... then the properties), or a "
                      "TopoSPAM vertex-model frame (.json). Relative paths: the working directory, then "
                      "TopoFEM's source directory; $TOPOFEM_SOURCE_DIR is replaced by the latter.");
    prm.declare_entry("Format", "auto", Selection(meshfree_formats()),
                      "'auto' chooses by the file's extension.");
    prm.declare_entry("Time", "file", Anything(),
                      "The model time of the frame: 'file' (the file's TimeValue array; an error if it "
                      "has none, e.g. TopoSPAM's Polar_Last.pvtp) or a number.");
    prm.leave_subsection();

    prm.enter_subsection("FEM");
    prm.declare_entry("Source", "output", Selection("output|scene|particles"),
                      "'output': a TopoFEM field output, 'File' is its solution.pvd (the frame at the "
                      "meshfree time is used), a .pvtu or a .vtu; the fields are evaluated at the particle "
                      "positions. 'scene': 'File' is a scene (.prm) that is run first, into the "
                      "subdirectory fem_run of this run's output directory, and its solution.pvd is used. "
                      "'particles': 'File' is a second meshfree frame (any meshfree format), compared at the "
                      "particles the two frames have in common ('Match particles').");
    prm.declare_entry("File", "", Anything(), "See 'Source'; relative paths as for 'Meshfree/File'.");
    prm.declare_entry("Scene result", "solution.pvd", Anything(),
                      "Source 'scene': the file of the scene's output directory to compare with: its "
                      "field output solution.pvd, or a particle file (.csv, .vtp: e.g. the spring "
                      "lattice's nodes_relaxed.csv), compared as for 'particles'.");
    prm.declare_entry("Time tolerance", "1e-6", Double(0),
                      "How far the FEM frame's time may be from the meshfree time.");
    prm.declare_entry("Periodic", "false", Bool(),
                      "Wrap particle positions into the FEM mesh's bounding box along every axis before "
                      "evaluating (doubly periodic domains such as TopoSPAM's [0,10)^2).");
    prm.declare_entry("Match particles", "by position", Selection("by position|by index"),
                      "Source 'particles': pair the particles of the two frames at equal positions "
                      "(within 1e-9 of the extent; e.g. TopoSPAM's Gd = 36 and 54 grids share 18^2 "
                      "points) or by their index (same number of particles).");
    prm.leave_subsection();

    prm.declare_entry("Fields", "polarity: 00-Polarization; velocity: 01-Velocity; pressure: 04-Pressure",
                      Anything(),
                      "The fields to compare, 'FEM name: meshfree name' separated by ';' (a name alone: the "
                      "same in both). The meshfree side may be a sum of fields, 'a + b - c' (spaces around "
                      "the signs), e.g. '04-Pressure + 21-FrankEnergy' for TopoFEM's active-fluid pressure, "
                      "which is Pi + f. TopoFEM's active fluid writes polarity, velocity, pressure, vorticity, "
                      "molecular field, frank energy; TopoSPAM's frames name theirs 00-Polarization, "
                      "01-Velocity, 04-Pressure, 21-FrankEnergy, ... Vector fields are compared in their "
                      "first 'Dimension' components.");
    prm.declare_entry("Up to a constant", "pressure", Anything(),
                      "FEM names of fields defined up to a constant: each side's mean over the compared "
                      "particles is subtracted first (',' separated).");
    prm.declare_entry("Up to sign", "", Anything(),
                      "FEM names of fields compared up to a global sign (e.g. a polarity whose sign "
                      "convention differs; ',' separated).");
    prm.declare_entry("Remove rigid motion", "false", Bool(),
                      "Source 'particles' matched by index: compare the particle positions as a shape, "
                      "after the rigid motion (translation, rotation) that best maps the meshfree positions "
                      "onto the other frame's (Kabsch), reported as the field 'positions'.");
    prm.declare_entry("Maps", "true", Bool(),
                      "Draw maps/<field>.png (meshfree, FEM, difference side by side; a 3D cloud on a planar "
                      "slice, 'Map slice ...'; vectors as their magnitude with in-plane arrows) and, for cell "
                      "statistics, maps/cell_statistics.png (histograms) with /usr/bin/python3 and matplotlib; the "
                      "script is copied into the output directory.");
    prm.declare_entry("Map slice normal", "z", Selection("x|y|z"),
                      "3D maps: the slice is the plane normal to this axis (in-plane axes: y, z for x; z, x for "
                      "y; x, y for z).");
    prm.declare_entry("Map slice position", "mid", Anything(),
                      "3D maps: the plane's coordinate along the normal, or 'mid': through the particle closest "
                      "to the middle of the cloud's extent.");
    prm.declare_entry("Map slice thickness", "auto", Anything(),
                      "3D maps: the particles within half of this of the plane are shown; 'auto': the particle "
                      "spacing (median distance to the nearest distinct neighbour: one layer of a lattice).");
    prm.leave_subsection();
  }

  namespace
  {
    template <int dim>
    class CompareModel : public Model
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      run(RunContext &context) override;

    private:
      // The FEM values of every compared field at the meshfree particles that
      // have one; `compared[i]` says which particles do.
      struct Sampled
      {
        std::vector<char>                          compared;
        std::map<std::string, std::vector<double>> fem; // full components, point-major
        std::map<std::string, unsigned int>        n_components;
        std::string                                description;
      };

      Sampled
      sample_fem_output(const std::filesystem::path &file, RunContext &context) const;
      Sampled
      sample_particles(RunContext &context) const;
      void
      run_scene(RunContext &context);
      void
      write_outputs(const Sampled &sampled, RunContext &context) const;
      void
      parse_fields(dealii::ParameterHandler &prm);
      void
      parse_cell_statistics(dealii::ParameterHandler &prm);
      ParticleData
      read_cell_frame(const std::filesystem::path &file) const;
      void
      run_cell_statistics(RunContext &context);
      void
      draw_maps(RunContext &context) const;

      ParticleData           meshfree;
      double                 time = 0;
      std::string            source;
      std::filesystem::path  fem_file;
      std::string            scene_result;
      bool                   particle_source = false; // the FEM side is a particle set
      double                 time_tolerance = 1e-6;
      bool                   periodic       = false;
      bool                   match_by_index = false;
      bool                   rigid_motion   = false;
      bool                   maps           = true;
      std::array<std::string, 3> map_slice; // normal, position, thickness
      std::vector<FieldPair> fields;

      // Mode 'cell statistics'.
      bool                     cell_mode = false;
      CellStatisticsOptions    cell_options;
      std::vector<std::string> cell_quantities;
      std::string              shapes = "none";
      CellFrameStatistics      meshfree_cells;

      // Source 'scene': the scene, parsed up front so that its errors stop the run before anything is written.
      std::unique_ptr<dealii::ParameterHandler> scene_prm;
      std::unique_ptr<Model>                    scene_model;
      std::filesystem::path                     scene_output;

      struct Result
      {
        std::string     fem, meshfree;
        unsigned int    n_components;
        FieldDifference difference;
        std::vector<double> meshfree_values, fem_values, difference_values; // compared particles only
      };
      mutable std::vector<Result> results;
      mutable std::vector<std::size_t> compared_particles;
    };

    template <int dim>
    void
    CompareModel<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string output_directory = prm.get("Output directory");
      prm.enter_subsection(section);
      prm.enter_subsection("Meshfree");
      const std::string mf = section + "/Meshfree/";
      const std::filesystem::path meshfree_file = existing_file(prm, "File", mf + "File");
      try
        {
          meshfree = read_meshfree(meshfree_file, prm.get("Format"));
        }
      catch (const DataError &e)
        {
          throw InputError(mf + "File", e.what());
        }
      if (meshfree.size() == 0)
        throw InputError(mf + "File", meshfree_file.string() + ": the frame has no particles");
      const std::string time_entry = prm.get("Time");
      if (time_entry == "file")
        {
          if (!meshfree.time)
            throw InputError(mf + "Time", meshfree_file.string() +
                                            " carries no time (no TimeValue array): set the frame's time here");
          time = *meshfree.time;
        }
      else if (const auto t = parse_number(time_entry))
        time = *t;
      else
        throw InputError(mf + "Time", "'" + time_entry + "' is neither 'file' nor a number");
      prm.leave_subsection();

      prm.enter_subsection("FEM");
      const std::string fe = section + "/FEM/";
      source               = prm.get("Source");
      time_tolerance       = prm.get_double("Time tolerance");
      periodic             = prm.get_bool("Periodic");
      match_by_index       = prm.get("Match particles") == "by index";
      fem_file             = existing_file(prm, "File", fe + "File");
      scene_result         = prm.get("Scene result");
      const std::string result_ext = std::filesystem::path(source == "scene" ? scene_result : fem_file.string())
                                       .extension()
                                       .string();
      particle_source = source == "particles" ||
                        (source == "scene" && result_ext != ".pvd" && result_ext != ".pvtu" && result_ext != ".vtu");
      prm.leave_subsection();

      cell_mode = prm.get("Mode") == "cell statistics";
      maps      = prm.get_bool("Maps");
      map_slice = {prm.get("Map slice normal"), prm.get("Map slice position"), prm.get("Map slice thickness")};
      for (const auto &[entry, word] : {std::pair{"Map slice position", "mid"}, std::pair{"Map slice thickness", "auto"}})
        if (const std::string value = prm.get(entry); value != word)
          {
            const auto x = parse_number(value);
            if (!x || (word == std::string("auto") && !(*x > 0)))
              throw InputError(section + "/" + entry, "'" + value + "' is neither '" + word + "' nor a " +
                                                         (word == std::string("auto") ? "positive " : "") + "number");
          }
      if (cell_mode)
        parse_cell_statistics(prm);
      else
        parse_fields(prm);
      prm.leave_subsection();


      if (source == "scene")
        {
          scene_prm = std::make_unique<dealii::ParameterHandler>();
          declare_scene_parameters(*scene_prm);
          SceneFile scene;
          try
            {
              scene.read(fem_file, *scene_prm);
              const std::string model = scene_prm->get("Model");
              if (model == "compare")
                throw InputError("Model", "a comparison cannot run another comparison");
              if (scene_prm->get_integer("Dimension") != dim)
                throw InputError("Dimension", "the scene is " + scene_prm->get("Dimension") +
                                                "D, the comparison " + std::to_string(dim) + "D");
              scene_output = std::filesystem::path(output_directory) / "fem_run";
              scene_prm->set("Output directory", scene_output.string());
              scene_model = ModelRegistry::create(model, dim);
              scene_model->parse_parameters(*scene_prm);
            }
          catch (const InputError &e)
            {
              const std::string message = e.what();
              const std::string where =
                e.entry_path.empty() || message.find(".prm:") != std::string::npos ?
                  message :
                  scene.where(e.entry_path) + "entry '" + e.entry_path + "': " + message;
              // "x.prm:5:" would make the front end take the message as located already.
              throw InputError(fe + "File",
                               "in the scene it names: " +
                                 std::regex_replace(where, std::regex(R"(\.prm:([0-9]+):)"), ".prm, line $1:"));
            }
        }
      else if (source == "output" && !cell_mode)
        {
          // Read now, so that a wrong file or a missing frame stops the run before anything is written.
          try
            {
              FemSnapshot<dim> check(fem_file, time, time_tolerance);
              for (const auto &f : fields)
                check.field(f.fem);
            }
          catch (const DataError &e)
            {
              throw InputError(fe + "File", e.what());
            }
        }
    }

    template <int dim>
    void
    CompareModel<dim>::parse_fields(dealii::ParameterHandler &prm)
    {
      const auto constant = split(prm.get("Up to a constant"), ','), sign = split(prm.get("Up to sign"), ',');
      for (const std::string &pair : split(prm.get("Fields"), ';'))
        {
          const auto names = split(pair, ':');
          if (names.empty() || names.size() > 2)
            throw InputError(section + "/Fields", "'" + pair + "' is not 'FEM name: meshfree name'");
          FieldPair f{names[0], names.back()};
          f.up_to_constant = std::find(constant.begin(), constant.end(), f.fem) != constant.end();
          f.up_to_sign     = std::find(sign.begin(), sign.end(), f.fem) != sign.end();
          try
            {
              add_combined_field(meshfree, f.meshfree);
              meshfree.field(f.meshfree);
            }
          catch (const DataError &e)
            {
              throw InputError(section + "/Fields", e.what());
            }
          fields.push_back(f);
        }
      // The default 'pressure' applies only if pressure is compared; names the user gives must be.
      for (const auto *list : {&constant, &sign})
        for (const std::string &name : *list)
          if (!(list == &constant && prm.get("Up to a constant") == "pressure") &&
              std::none_of(fields.begin(), fields.end(), [&](const FieldPair &f) { return f.fem == name; }))
            throw InputError(section + (list == &constant ? "/Up to a constant" : "/Up to sign"),
                             "'" + name + "' is not one of the compared fields (the FEM names in 'Fields')");
      rigid_motion = prm.get_bool("Remove rigid motion");
      if (rigid_motion && !(particle_source && match_by_index))
        throw InputError(section + "/Remove rigid motion",
                         "needs particles on the FEM side ('FEM/Source = particles', or a scene whose result is a "
                         "particle file) matched 'by index' (the same particles in both frames)");
      if (fields.empty() && !rigid_motion)
        throw InputError(section + "/Fields", "no field to compare");
    }

    template <int dim>
    void
    CompareModel<dim>::parse_cell_statistics(dealii::ParameterHandler &prm)
    {
      const std::string entry = section + "/Cell statistics/";
      auto measure = [](const std::string &name) {
        return name == "fan" ? CellAreaMeasure::fan : name == "polygon" ? CellAreaMeasure::polygon : CellAreaMeasure::spherical;
      };
      prm.enter_subsection("Cell statistics");
      cell_quantities             = split(prm.get("Statistics"), ',');
      cell_options.area           = measure(prm.get("Cell area"));
      cell_options.polarity_field = prm.get("Polarity field");
      shapes                      = prm.get("Shapes");
      prm.enter_subsection("Energy");
      cell_options.area_stiffness      = prm.get_double("Area stiffness");
      cell_options.preferred_area      = prm.get_double("Preferred area");
      cell_options.bond_tension        = prm.get_double("Bond tension");
      cell_options.perimeter_stiffness = prm.get_double("Perimeter stiffness");
      cell_options.energy_area         = measure(prm.get("Cell area"));
      prm.leave_subsection();
      prm.leave_subsection();
      if (prm.get_bool("Remove rigid motion"))
        throw InputError(section + "/Remove rigid motion",
                         "is for 'Mode = fields'; with cell statistics, 'Cell statistics/Shapes' compares shapes");
      if (cell_quantities.empty() && shapes == "none")
        throw InputError(entry + "Statistics", "nothing to compare (and 'Shapes = none')");
      const bool needs_polarity =
        std::any_of(cell_quantities.begin(), cell_quantities.end(), [](const std::string &q) {
          return q == "polarity order" || q == "rotational order";
        });
      try
        {
          meshfree_cells = cell_statistics(meshfree, cell_options);
        }
      catch (const DataError &e)
        {
          throw InputError(section + "/Meshfree/File", e.what());
        }
      if (needs_polarity && !meshfree_cells.polarity_order)
        throw InputError(entry + "Polarity field",
                         meshfree.source + ": no polarity ('auto' looks for the cell fields cells_polarity and "
                                           "polarity); name it here or leave the polarity and rotational order out");
      // A FEM frame that is already there is checked now, before anything is written.
      if (source != "scene")
        try
          {
            if (needs_polarity && !cell_statistics(read_cell_frame(fem_file), cell_options).polarity_order)
              throw DataError(fem_file.string() + ": no polarity cell field (see 'Cell statistics/Polarity field')");
          }
        catch (const DataError &e)
          {
            throw InputError(section + "/FEM/File", e.what());
          }
    }

    template <int dim>
    ParticleData
    CompareModel<dim>::read_cell_frame(const std::filesystem::path &file) const
    {
      if (lower_case_extension(file) == ".pvd")
        return read_meshfree(pvd_frame(file, time, time_tolerance).second);
      return read_meshfree(file);
    }

    template <int dim>
    void
    CompareModel<dim>::run_scene(RunContext &context)
    {
      context.log() << "Compare: running the scene " << fem_file.string() << " into " << scene_output.string()
                    << std::endl;
      if (context.is_root())
        {
          std::filesystem::create_directories(scene_output);
          std::ofstream text(scene_output / "parameters.prm");
          scene_prm->print_parameters(text, dealii::ParameterHandler::ShortPRM);
          std::filesystem::copy_file(fem_file, scene_output / "original.prm",
                                     std::filesystem::copy_options::overwrite_existing);
        }
      MPI_Barrier(context.communicator());
      {
        RunContext scene_context(context.communicator(), scene_output);
        scene_model->run(scene_context);
      }
      // Rank 0 completes the scene's solution.pvd; nobody reads it before.
      MPI_Barrier(context.communicator());
      fem_file = scene_output / scene_result;
    }

    template <int dim>
    typename CompareModel<dim>::Sampled
    CompareModel<dim>::sample_fem_output(const std::filesystem::path &file, RunContext &context) const
    {
      // Each process reads its share of the frame (its pieces) and evaluates
      // the particles that lie in it.
      std::array<bool, dim> directions;
      directions.fill(periodic);
      const DistributedFemEvaluation<dim> fem(context.communicator(), file, time, time_tolerance, directions);
      if (fem.time() && std::abs(*fem.time() - time) > time_tolerance)
        throw DataError(fem.file().string() + ": the frame is at t = " + std::to_string(*fem.time()) +
                        ", the meshfree frame at t = " + std::to_string(time));
      std::vector<std::string> names;
      Sampled                  s;
      for (const auto &f : fields)
        {
          names.push_back(f.fem);
          s.n_components[f.fem] = fem.n_components(f.fem);
        }
      std::vector<dealii::Point<dim>> points(meshfree.size());
      for (std::size_t i = 0; i < points.size(); ++i)
        for (int d = 0; d < dim; ++d)
          points[i][d] = meshfree.points[i][d];
      auto values = fem.evaluate(points, names);
      s.compared  = std::move(values.found);
      s.fem       = std::move(values.values);

      std::ostringstream d;
      d << fem.file().string() << " (t = " << (fem.time() ? std::to_string(*fem.time()) : "?") << ", "
        << fem.n_patches() << " cells of degree " << fem.degree() << (periodic ? ", periodic" : "");
      if (const unsigned int n = dealii::Utilities::MPI::n_mpi_processes(context.communicator()); n > 1)
        d << ", evaluated in " << n << " shares";
      d << ")";
      s.description = d.str();
      return s;
    }

    template <int dim>
    typename CompareModel<dim>::Sampled
    CompareModel<dim>::sample_particles(RunContext &) const
    {
      ParticleData other = read_meshfree(fem_file);
      Sampled      s;
      const std::size_t n = meshfree.size();
      s.compared.assign(n, 0);
      std::vector<long> partner(n, -1);
      if (match_by_index)
        {
          if (other.size() != n)
            throw DataError(fem_file.string() + ": " + std::to_string(other.size()) + " particles, the meshfree frame " +
                            std::to_string(n) + " (matching by index needs the same particles)");
          for (std::size_t i = 0; i < n; ++i)
            partner[i] = i;
        }
      else
        {
          double extent = 0;
          for (const auto &p : other.points)
            extent = std::max(extent, p.norm());
          const double tolerance = 1e-9 * std::max(extent, 1.0);
          std::map<std::array<long long, 3>, std::size_t> index;
          auto key = [&](const dealii::Point<3> &p) {
            return std::array<long long, 3>{std::llround(p[0] / tolerance / 1e3),
                                            std::llround(p[1] / tolerance / 1e3),
                                            std::llround(p[2] / tolerance / 1e3)};
          };
          for (std::size_t j = 0; j < other.size(); ++j)
            index[key(other.points[j])] = j;
          for (std::size_t i = 0; i < n; ++i)
            if (const auto it = index.find(key(meshfree.points[i])); it != index.end() &&
                meshfree.points[i].distance(other.points[it->second]) <= 1e3 * tolerance)
              partner[i] = it->second;
        }
      for (const auto &f : fields)
        {
          add_combined_field(other, f.meshfree);
          const PointField &o = [&]() -> const PointField & {
            try
              {
                return other.field(f.meshfree);
              }
            catch (const DataError &)
              {
                return other.field(f.fem);
              }
          }();
          s.n_components[f.fem] = o.n_components;
          auto &v               = s.fem[f.fem];
          v.assign(n * o.n_components, 0.0);
          for (std::size_t i = 0; i < n; ++i)
            if (partner[i] >= 0)
              for (unsigned int c = 0; c < o.n_components; ++c)
                v[i * o.n_components + c] = o(partner[i], c);
        }
      if (rigid_motion)
        {
          s.n_components["positions"] = 3;
          auto &v                     = s.fem["positions"];
          for (std::size_t i = 0; i < n; ++i)
            for (unsigned int c = 0; c < 3; ++c)
              v.push_back(other.points[partner[i]][c]);
        }
      for (std::size_t i = 0; i < n; ++i)
        s.compared[i] = partner[i] >= 0;
      s.description = fem_file.string() + " (" + std::to_string(other.size()) + " particles, matched " +
                      (match_by_index ? "by index" : "by position") + ")";
      return s;
    }

    template <int dim>
    void
    CompareModel<dim>::run(RunContext &context)
    {
      if (cell_mode)
        return run_cell_statistics(context);
      if (source == "scene")
        run_scene(context);
      Sampled sampled;
      try
        {
          sampled = particle_source ? sample_particles(context) : sample_fem_output(fem_file, context);
        }
      catch (const DataError &e)
        {
          throw InputError(section + "/FEM/File", e.what());
        }

      compared_particles.clear();
      for (std::size_t i = 0; i < meshfree.size(); ++i)
        if (sampled.compared[i])
          compared_particles.push_back(i);
      const std::size_t n = compared_particles.size();
      context.log() << "Compare: " << meshfree.source << " (" << meshfree.size() << " particles, t = " << time
                    << ") against " << sampled.description << "; " << n << " particles compared" << std::endl;
      if (n == 0)
        throw InputError(section + "/FEM/File", "no particle of the meshfree frame lies in the FEM domain "
                                                "(or has a partner); is 'Periodic' needed?");

      std::vector<FieldPair> compared = fields;
      if (rigid_motion)
        compared.push_back(FieldPair{"positions", "positions"});
      std::vector<dealii::Point<3>> aligned;
      if (rigid_motion)
        {
          std::vector<dealii::Point<3>> fixed;
          for (std::size_t k : compared_particles)
            {
              aligned.push_back(meshfree.points[k]);
              fixed.emplace_back(sampled.fem["positions"][3 * k], sampled.fem["positions"][3 * k + 1],
                                 sampled.fem["positions"][3 * k + 2]);
            }
          const RigidMotion motion = remove_rigid_motion(aligned, fixed);
          context.log() << "Compare: rigid motion removed: translation " << motion.translation << ", rotation "
                        << motion.rotation << std::endl;
        }

      results.clear();
      for (const auto &f : compared)
        {
          const bool         is_positions = f.fem == "positions" && rigid_motion;
          const PointField  *mf           = is_positions ? nullptr : &meshfree.field(f.meshfree);
          const unsigned int nf = sampled.n_components[f.fem], nm = is_positions ? 3 : mf->n_components;
          if ((nf == 1) != (nm == 1))
            throw InputError(section + "/Fields", "'" + f.fem + "' has " + std::to_string(nf) + " components, '" +
                                                    f.meshfree + "' " + std::to_string(nm));
          const unsigned int nc = is_positions ? 3 : std::min<unsigned int>({nf, nm, dim});
          Result             r{f.fem, f.meshfree, nc, {}, {}, {}, {}};
          for (std::size_t j = 0; j < n; ++j)
            {
              const std::size_t i = compared_particles[j];
              for (unsigned int c = 0; c < nc; ++c)
                {
                  r.meshfree_values.push_back(is_positions ? aligned[j][c] : (*mf)(i, c));
                  r.fem_values.push_back(sampled.fem[f.fem][i * nf + c]);
                }
            }
          r.difference = compare_fields(r.meshfree_values, r.fem_values, nc, {f.up_to_constant, f.up_to_sign},
                                        &r.difference_values);
          results.push_back(std::move(r));
        }

      Statistics &stats = context.statistics();
      context.log() << "  field            particles   relative L2     max |diff|   max |diff|/max|FEM|" << std::endl;
      for (const Result &r : results)
        {
          stats.add("Field", r.fem);
          stats.add("Meshfree field", r.meshfree);
          stats.add("Time", time);
          stats.add("Particles", double(r.difference.n_points));
          stats.add("Relative L2 difference", r.difference.relative_l2);
          stats.add("Max difference", r.difference.max_abs);
          stats.add("Max relative difference", r.difference.max_relative);
          stats.add("Offset removed", r.difference.offset.empty() ? 0.0 : r.difference.offset[0]);
          stats.add("Sign", double(r.difference.sign));
          stats.end_row();
          context.log() << "  " << std::left << std::setw(16) << r.fem << std::right << std::setw(10)
                        << r.difference.n_points << std::setw(14) << std::setprecision(5) << r.difference.relative_l2
                        << std::setw(15) << r.difference.max_abs << std::setw(15) << r.difference.max_relative
                        << (r.difference.sign < 0 ? "   (sign flipped)" : "") << std::endl;
        }
      stats.flush();
      if (context.is_root())
        {
          stats.write_csv(context.output_directory() / "statistics.csv");
          write_outputs(sampled, context);
        }
      context.set_main_result("difference.vtp");
    }

    template <int dim>
    void
    CompareModel<dim>::write_outputs(const Sampled &, RunContext &context) const
    {
      // difference.vtp: the compared particles with both fields and their difference.
      std::vector<dealii::Point<3>> points;
      std::vector<PointArray>       arrays;
      for (std::size_t i : compared_particles)
        points.push_back(meshfree.points[i]);
      for (const Result &r : results)
        for (const char *kind : {"meshfree", "fem", "difference"})
          arrays.push_back({std::string(kind) + " " + r.fem, r.n_components,
                            kind[0] == 'm' ? &r.meshfree_values : kind[0] == 'f' ? &r.fem_values : &r.difference_values});
      write_point_arrays(context.output_path("difference.vtp"), points, arrays);
      std::ofstream csv(context.output_path("particles.csv"));
      csv << std::setprecision(10) << "x,y,z";
      for (const Result &r : results)
        for (const char *kind : {"meshfree", "fem", "difference"})
          for (unsigned int c = 0; c < r.n_components; ++c)
            csv << "," << kind << ":" << r.fem << ":" << c;
      csv << "\n";
      for (std::size_t j = 0; j < compared_particles.size(); ++j)
        {
          const auto &x = meshfree.points[compared_particles[j]];
          csv << x[0] << "," << x[1] << "," << x[2];
          for (const Result &r : results)
            for (const std::vector<double> *v : {&r.meshfree_values, &r.fem_values, &r.difference_values})
              for (unsigned int c = 0; c < r.n_components; ++c)
                csv << "," << (*v)[j * r.n_components + c];
          csv << "\n";
        }
      csv.close();
      draw_maps(context);
    }

    template <int dim>
    void
    CompareModel<dim>::run_cell_statistics(RunContext &context)
    {
      if (source == "scene")
        run_scene(context);
      ParticleData        other;
      CellFrameStatistics fem_cells;
      try
        {
          other     = read_cell_frame(fem_file);
          fem_cells = cell_statistics(other, cell_options);
        }
      catch (const DataError &e)
        {
          throw InputError(section + "/FEM/File", e.what());
        }
      const CellFrameStatistics &mf = meshfree_cells;
      context.log() << "Compare: cell statistics of " << meshfree.source << " (" << meshfree.polygons.size()
                    << " cells, " << meshfree.size() << " junctions, t = " << time << ") against " << other.source
                    << " (" << other.polygons.size() << " cells, " << other.size() << " junctions)" << std::endl;

      Statistics &stats = context.statistics();
      context.log() << "  statistic          cells   relative diff   max |diff|      meshfree         FEM" << std::endl;
      auto row = [&](const std::string &name, std::size_t n, double relative, double max_abs, double max_relative,
                     double mean_a, double mean_b, std::optional<double> std_a, std::optional<double> std_b) {
        stats.add("Field", name);
        stats.add("Meshfree field", "cells");
        stats.add("Time", time);
        stats.add("Particles", double(n));
        stats.add("Relative L2 difference", relative);
        stats.add("Max difference", max_abs);
        stats.add("Max relative difference", max_relative);
        stats.add("Meshfree mean", mean_a);
        stats.add("FEM mean", mean_b);
        if (std_a)
          {
            stats.add("Meshfree std", *std_a);
            stats.add("FEM std", *std_b);
          }
        stats.add("Meshfree cells", double(meshfree.polygons.size()));
        stats.add("FEM cells", double(other.polygons.size()));
        context.log() << "  " << std::left << std::setw(16) << name << std::right << std::setw(8) << n
                      << std::setw(16) << std::setprecision(5) << relative << std::setw(13) << max_abs
                      << std::setw(14) << mean_a << std::setw(12) << mean_b << std::endl;
      };
      auto number = [&](const std::string &name, double a, double b) {
        const double d = std::abs(a - b), relative = b != 0 ? d / std::abs(b) : (d > 0 ? INFINITY : 0.0);
        row(name, meshfree.polygons.size(), relative, d, relative, a, b, std::nullopt, std::nullopt);
        stats.end_row();
      };
      const std::map<std::string, std::pair<const std::vector<double> *, const std::vector<double> *>> samples = {
        {"area", {&mf.area, &fem_cells.area}},
        {"perimeter", {&mf.perimeter, &fem_cells.perimeter}},
        {"shape index", {&mf.shape_index, &fem_cells.shape_index}},
        {"neighbours", {&mf.neighbours, &fem_cells.neighbours}}};
      for (const std::string &q : cell_quantities)
        if (const auto it = samples.find(q); it != samples.end())
          {
            const DistributionDifference d = compare_distributions(*it->second.first, *it->second.second);
            row(q, meshfree.polygons.size(), d.relative_l2, d.max_abs, d.max_relative, d.mean_a, d.mean_b, d.std_a,
                d.std_b);
            stats.end_row();
          }
        else if (q == "polarity order" || q == "rotational order")
          {
            const bool polarity = q == "polarity order";
            const auto a = polarity ? mf.polarity_order : mf.rotational_order,
                       b = polarity ? fem_cells.polarity_order : fem_cells.rotational_order;
            if (!b)
              throw InputError(section + "/FEM/File",
                               other.source + ": no polarity cell field (see 'Cell statistics/Polarity field')");
            number(q, *a, *b);
          }
        else if (q == "radius")
          {
            row(q, meshfree.size(), std::abs(mf.radius - fem_cells.radius) / fem_cells.radius,
                std::abs(mf.radius - fem_cells.radius), std::abs(mf.radius - fem_cells.radius) / fem_cells.radius,
                mf.radius, fem_cells.radius, mf.radius_std, fem_cells.radius_std);
            stats.end_row();
          }
        else if (q == "energy")
          number(q, mf.energy, fem_cells.energy);

      // Shapes node by node, after the best rigid motion of the meshfree points onto the FEM ones.
      std::vector<dealii::Point<3>> aligned, fixed;
      std::vector<double>           a_values, b_values, difference;
      if (shapes != "none")
        {
          const bool by_cell = shapes == "cell centres by index";
          aligned            = by_cell ? mf.cell_centres : meshfree.points;
          fixed              = by_cell ? fem_cells.cell_centres : other.points;
          if (aligned.size() != fixed.size())
            throw InputError(section + "/Cell statistics/Shapes",
                             "the frames have " + std::to_string(aligned.size()) + " and " +
                               std::to_string(fixed.size()) + (by_cell ? " cells" : " junctions") +
                               "; comparing them by index needs the same number");
          const RigidMotion motion = remove_rigid_motion(aligned, fixed);
          for (std::size_t i = 0; i < aligned.size(); ++i)
            for (unsigned int c = 0; c < 3; ++c)
              {
                a_values.push_back(aligned[i][c]);
                b_values.push_back(fixed[i][c]);
              }
          // Up to a constant: the norm is about the centroid (equal after the motion), not the origin.
          const FieldDifference d = compare_fields(a_values, b_values, 3, {true, false}, &difference);
          const dealii::Tensor<2, 3> &R     = motion.rotation;
          const double                angle = std::acos(std::clamp((trace(R) - 1) / 2, -1.0, 1.0));
          const dealii::Tensor<1, 3>  axis({R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]});
          const std::string           name = by_cell ? "cell centres" : "junctions";
          row(name, aligned.size(), d.relative_l2, d.max_abs, d.max_relative, 0, 0, std::nullopt, std::nullopt);
          stats.add("Rotation angle", angle);
          for (unsigned int c = 0; c < 3; ++c)
            stats.add(std::string("Rotation axis ") + "xyz"[c], axis.norm() > 0 ? axis[c] / axis.norm() : 0.0);
          for (unsigned int c = 0; c < 3; ++c)
            stats.add(std::string("Translation ") + "xyz"[c], motion.translation[c]);
          stats.end_row();
          context.log() << "Compare: rigid motion removed: rotation by " << angle << " about " << axis
                        << ", translation " << motion.translation << std::endl;
        }
      stats.flush();
      if (!context.is_root())
        return;
      stats.write_csv(context.output_directory() / "statistics.csv");
      std::ofstream cells(context.output_path("cells.csv"));
      cells << std::setprecision(10) << "frame,cell,area,perimeter,shape index,neighbours\n";
      for (const CellFrameStatistics *frame : {&mf, static_cast<const CellFrameStatistics *>(&fem_cells)})
        for (std::size_t a = 0; a < frame->area.size(); ++a)
          cells << (frame == &mf ? "meshfree" : "fem") << "," << a << "," << frame->area[a] << ","
                << frame->perimeter[a] << "," << frame->shape_index[a] << "," << frame->neighbours[a] << "\n";
      cells.close();
      if (shapes != "none")
        {
          write_point_arrays(context.output_path("difference.vtp"), fixed,
                             {{"meshfree positions", 3, &a_values},
                              {"fem positions", 3, &b_values},
                              {"difference positions", 3, &difference}});
          context.set_main_result("difference.vtp");
        }
      draw_maps(context);
    }

    template <int dim>
    void
    CompareModel<dim>::draw_maps(RunContext &context) const
    {
      if (!maps)
        return;
      const std::filesystem::path script = context.output_path("compare_maps.py");
      std::filesystem::copy_file(std::filesystem::path(TOPOFEM_SOURCE_DIR) / "source/compare/compare_maps.py",
                                 script,
                                 std::filesystem::copy_options::overwrite_existing);
      if (!std::filesystem::exists("/usr/bin/python3"))
        {
          context.log() << "Compare: no /usr/bin/python3, so no maps (run " << script.string() << " later)"
                        << std::endl;
          return;
        }
      const std::string command = "/usr/bin/python3 '" + script.string() + "' '" +
                                  context.output_directory().string() + "' " + map_slice[0] + " " + map_slice[1] +
                                  " " + map_slice[2] + " > '" +
                                  context.output_path("maps.log").string() + "' 2>&1";
      if (std::system(command.c_str()) == 0)
        context.log() << "Compare: maps in " << context.output_path("maps").string() << "/" << std::endl;
      else
        context.log() << "Compare: the maps could not be drawn (see maps.log)" << std::endl;
    }
  } // namespace

  std::unique_ptr<Model>
  create_model(const unsigned int dim)
  {
    if (dim == 2)
      return std::make_unique<CompareModel<2>>();
    return std::make_unique<CompareModel<3>>();
  }
} // namespace topofem::compare

TOPOFEM_REGISTER_MODEL("compare",
                       "a meshfree frame (TopoSPAM/OpenFPM particles: .vtp/.pvtp, OpenFPM .csv, vertex-model "
                       ".json) against a TopoFEM result at the same time (a field output, a scene run first, or "
                       "another particle frame): FEM fields evaluated at the particles (exact for the output "
                       "degree, periodic wrap), relative L2 and max differences per field (up to a constant or "
                       "sign where asked), difference.vtp and PNG maps (3D: planar slices); or two vertex-model "
                       "frames by their cell statistics and shapes after the rigid motion.",
                       &topofem::compare::create_model,
                       &topofem::compare::declare_parameters)
