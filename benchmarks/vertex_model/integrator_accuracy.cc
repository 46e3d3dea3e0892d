// Benchmark (label "benchmark"): explicit Euler versus adaptive Dormand–Prince
// for the organoid case (prm/organoid_rotation.prm without noise, so that runs
// are comparable; relaxed start, T1 on). Reference: Dormand–Prince with
// tolerance 1e-9. For each run: the largest relative deviation of Omega_z(t)
// from the reference over the frames t = 2, 4, ..., 200, the number of force
// evaluations and the CPU time. Prints a table for doc/vertex_model.md.

#include <deal.II/base/mpi.h>

#include <topofem/core/run_context.h>
#include <topofem/vertex_model/vertex_model.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace topofem;
namespace fs = std::filesystem;

namespace
{
  struct Run
  {
    std::vector<double> omega;
    double              cpu = 0, evaluations = 0, steps = 0, wall = 0; // wall: dynamics only
  };

  Run
  run(const std::string &stepping)
  {
    dealii::ParameterHandler prm;
    prm.declare_entry("Dimension", "3", dealii::Patterns::Integer(2, 3));
    vertex_model::VertexModel::declare_parameters(prm);
    prm.parse_input_from_string(
      "subsection Vertex model\n subsection Initial tissue\n  set Source = TopoSPAM file\n  set File name = " +
      std::string(TOPOFEM_SOURCE_DIR) +
      "/../shared/reference/topospam/vertex_model/input_files/random/200/random200v1.txt\n"
      "  set Relax before the run = true\n end\n"
      " subsection Relaxation\n  set Gradient tolerance = 1e-6\n  set Maximum iterations = 20000\n end\n"
      " subsection Activity\n  set Traction = 0.02\n end\n"
      " subsection Polarity\n  set Initial polarity = axisymmetric\n  set Alignment rate = 0.005\n end\n"
      " subsection Time stepping\n  set End time = 200\n" + stepping + " end\n"
      " subsection Output\n  set Write frames = false\n  set Frame interval = 2\n  set Plots = false\n end\nend\n");
    vertex_model::VertexModel model;
    model.parse_parameters(prm);
    const fs::path dir = fs::temp_directory_path() / "topofem_vm_integrators";
    fs::create_directories(dir);
    Run r;
    {
      RunContext    context(MPI_COMM_WORLD, dir);
      const clock_t c0 = std::clock();
      model.run(context);
      r.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    }
    // Columns: see the statistics header.
    std::ifstream            in(dir / "statistics");
    std::vector<std::string> names;
    for (std::string line; std::getline(in, line);)
      {
        if (line.rfind("# ", 0) == 0)
          {
            names.push_back(line.substr(line.find(": ") + 2));
            continue;
          }
        std::istringstream  s(line);
        std::vector<double> v;
        for (double x; s >> x;)
          v.push_back(x);
        for (std::size_t i = 0; i < names.size() && i < v.size(); ++i)
          {
            if (names[i] == "Omega_z")
              r.omega.push_back(v[i]);
            if (names[i] == "force evaluations")
              r.evaluations = v[i];
            if (names[i] == "step")
              r.steps = v[i];
            if (names[i] == "wall seconds")
              r.wall = v[i];
          }
      }
    return r;
  }

  double
  deviation(const Run &a, const Run &ref)
  {
    double worst = 0;
    for (std::size_t i = 1; i < ref.omega.size() && i < a.omega.size(); ++i)
      worst = std::max(worst, std::abs(a.omega[i] / ref.omega[i] - 1));
    return a.omega.size() == ref.omega.size() ? worst : 1e300;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const Run ref = run("  set Integrator = Dormand-Prince\n  set Tolerance = 1e-9\n  set Time step = 0.01\n");
  std::ostringstream table;
  table << "| integrator | setting | steps | force evaluations | wall s (dynamics, frames included) | max rel. deviation of Omega_z |\n"
           "|---|---|---|---|---|---|\n";
  for (const double dt : {1.6, 1.0, 0.8, 0.4, 0.2, 0.1, 0.05, 0.01})
    {
      std::ostringstream s;
      s << "  set Integrator = explicit Euler\n  set Time step = " << dt << "\n";
      Run r;
      try
        {
          r = run(s.str());
        }
      catch (const std::exception &e)
        {
          table << "| explicit Euler | dt = " << dt << " | unstable: " << std::string(e.what()).substr(0, 60) << " | | | |\n";
          continue;
        }
      table << "| explicit Euler | dt = " << dt << " | " << r.steps << " | " << r.evaluations << " | " << std::setprecision(3)
            << r.wall << " | " << deviation(r, ref) << " |\n";
    }
  for (const double tol : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6})
    {
      std::ostringstream s;
      s << "  set Integrator = Dormand-Prince\n  set Time step = 0.1\n  set Tolerance = " << tol << "\n";
      Run r;
      try
        {
          r = run(s.str());
        }
      catch (const std::exception &e)
        {
          table << "| Dormand-Prince | tol = " << tol << " | failed: " << std::string(e.what()).substr(0, 60) << " | | | |\n";
          continue;
        }
      table << "| Dormand-Prince | tol = " << tol << " | " << r.steps << " | " << r.evaluations << " | " << std::setprecision(3)
            << r.wall << " | " << deviation(r, ref) << " |\n";
    }
  std::cout << '\n' << table.str();
  return 0;
}
