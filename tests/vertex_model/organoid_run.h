#pragma once
// The organoid case of prm/organoid_rotation.prm (TopoSPAM's random200v1,
// relaxed start, F = 0.02, gamma_p = 0.005, T1 on) without noise, so that runs
// with different integrators are comparable, run to `end_time` with a frame
// every `frame_interval`; returns Omega_z per frame and the run's cost. Shared
// by the integrator test and benchmark.

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/run_context.h>
#include <topofem/vertex_model/vertex_model.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace vm_test
{
  using Columns = std::map<std::string, std::vector<double>>;

  // Runs the vertex model on the parameter text `scene` in a temporary
  // directory and returns the statistics file's columns.
  inline Columns
  run_scene(const std::string &scene, const std::string &directory_name)
  {
    namespace fs = std::filesystem;
    dealii::ParameterHandler prm;
    prm.declare_entry("Dimension", "3", dealii::Patterns::Integer(2, 3));
    topofem::vertex_model::VertexModel::declare_parameters(prm);
    prm.parse_input_from_string(scene);
    topofem::vertex_model::VertexModel model;
    model.parse_parameters(prm);
    const fs::path dir = fs::temp_directory_path() / directory_name;
    fs::create_directories(dir);
    {
      topofem::RunContext context(MPI_COMM_WORLD, dir);
      model.run(context);
    }
    Columns                  columns;
    std::ifstream            in(dir / "statistics");
    std::vector<std::string> names;
    for (std::string line; std::getline(in, line);)
      {
        if (line.rfind("# ", 0) == 0)
          {
            names.push_back(line.substr(line.find(": ") + 2));
            continue;
          }
        std::istringstream s(line);
        std::size_t        i = 0;
        for (double x; s >> x && i < names.size(); ++i)
          columns[names[i]].push_back(x);
      }
    return columns;
  }

  struct OrganoidRun
  {
    std::vector<double> times, omega, torque_residual;
    double steps = 0, evaluations = 0, factorisations = 0, wall = 0, integration = 0, integration_cpu = 0; // wall: dynamics, frames included
  };

  // `stepping`: entries of the subsection Time stepping, one "  set ... = ...\n" each.
  inline OrganoidRun
  run_organoid(const std::string &stepping, const double end_time, const double frame_interval,
               const std::string &directory_name)
  {
    std::ostringstream input;
    input << "subsection Vertex model\n subsection Initial tissue\n  set Source = TopoSPAM file\n"
             "  set File name = "
          << TOPOFEM_SOURCE_DIR
          << "/../shared/reference/topospam/vertex_model/input_files/random/200/random200v1.txt\n"
             "  set Relax before the run = true\n end\n"
             " subsection Relaxation\n  set Gradient tolerance = 1e-6\n  set Maximum iterations = 20000\n end\n"
             " subsection Activity\n  set Traction = 0.02\n end\n"
             " subsection Polarity\n  set Initial polarity = axisymmetric\n  set Alignment rate = 0.005\n end\n"
             " subsection Time stepping\n  set End time = "
          << end_time << "\n"
          << stepping
          << " end\n subsection Output\n  set Write frames = false\n  set Frame interval = " << frame_interval
          << "\n  set Plots = false\n end\nend\n";
    Columns     c = run_scene(input.str(), directory_name);
    OrganoidRun r;
    r.times           = c["time"];
    r.omega           = c["Omega_z"];
    r.torque_residual = c["max torque residual"];
    auto last         = [&](const std::string &name) { return c[name].empty() ? 0. : c[name].back(); };
    r.evaluations     = last("force evaluations");
    r.steps           = last("step");
    r.factorisations  = last("factorisations");
    r.wall            = last("wall seconds");
    r.integration     = last("integration seconds");
    r.integration_cpu = last("integration CPU seconds");
    return r;
  }

  // Largest |Omega_z(t)/Omega_z,ref(t) - 1| over the frames after t = 0 (1e300
  // if the runs do not have the same frames).
  inline double
  omega_deviation(const OrganoidRun &a, const OrganoidRun &reference)
  {
    if (a.omega.size() != reference.omega.size() || a.omega.size() < 2)
      return 1e300;
    double worst = 0;
    for (std::size_t i = 1; i < reference.omega.size(); ++i)
      worst = std::max(worst, std::abs(a.omega[i] / reference.omega[i] - 1));
    return std::isfinite(worst) ? worst : 1e300;
  }
} // namespace vm_test
