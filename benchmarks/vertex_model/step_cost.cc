// Benchmark (label "benchmark"): wall time per explicit step of the vertex
// model versus the number of cells, on generated spherical Voronoi tissues
// (Fibonacci points: random points give tiny bonds that collapse within one
// explicit step of 0.2) with
// the organoid parameters (K = A0 = 1, Lambda = 0.2, F = 0.02, gamma_p = 0.005,
// Dr = 0.001, T1 on, dt = 0.2), no output. Prints a table for doc/vertex_model.md.

#include <deal.II/base/mpi.h>

#include <topofem/core/run_context.h>
#include <topofem/vertex_model/vertex_model.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>

using namespace topofem;
namespace fs = std::filesystem;

namespace
{
  struct Cost
  {
    double wall, cpu; // seconds per step
  };

  Cost
  seconds_per_step(const std::string &tissue, unsigned int steps, const std::string &extra = "")
  {
    dealii::ParameterHandler prm;
    prm.declare_entry("Dimension", "3", dealii::Patterns::Integer(2, 3));
    vertex_model::VertexModel::declare_parameters(prm);
    prm.parse_input_from_string("subsection Vertex model\n" + tissue +
                                " subsection Activity\n  set Traction = 0.02\n end\n"
                                " subsection Polarity\n  set Initial polarity = axisymmetric\n"
                                "  set Alignment rate = 0.005\n  set Rotational diffusion = 0.001\n end\n"
                                " subsection Time stepping\n  set Time step = 0.2\n  set End time = " +
                                std::to_string(0.2 * steps) + "\n end\n" + extra +
                                " subsection Output\n  set Write frames = false\n  set Frame interval = 1e9\n  set Plots = false\n end\n"
                                "end\n");
    vertex_model::VertexModel model;
    model.parse_parameters(prm);
    const fs::path dir = fs::temp_directory_path() / "topofem_vm_bench";
    fs::create_directories(dir);
    RunContext context(MPI_COMM_WORLD, dir);
    const auto    start = std::chrono::steady_clock::now();
    const clock_t cpu0  = std::clock();
    model.run(context);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps,
            double(std::clock() - cpu0) / CLOCKS_PER_SEC / steps};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string organoid = " subsection Initial tissue\n  set Source = TopoSPAM file\n  set File name = " +
                               std::string(TOPOFEM_SOURCE_DIR) +
                               "/../shared/reference/topospam/vertex_model/input_files/random/200/random200v1.txt\n end\n";
  std::vector<std::pair<std::string, Cost>> rows;
  rows.emplace_back("TopoSPAM random200v1 (Nc = 200)", seconds_per_step(organoid, 20000));
  for (const unsigned int n : {200u, 1000u, 3000u, 10000u})
    {
      const std::string gen = " subsection Initial tissue\n  set Source = generated\n  set Number of cells = " +
                              std::to_string(n) + "\n  set Point distribution = Fibonacci\n end\n";
      rows.emplace_back("Fibonacci Voronoi, Nc = " + std::to_string(n), seconds_per_step(gen, n <= 1000 ? 10000 : 1000));
    }
  std::cout << "\n| tissue | wall us per step | CPU us per step | CPU ns per step and cell |\n|---|---|---|---|\n";
  for (const auto &[name, s] : rows)
    {
      const unsigned int nc = name.find("10000") != std::string::npos ? 10000 :
                              name.find("3000") != std::string::npos  ? 3000 :
                              name.find("1000") != std::string::npos  ? 1000 : 200;
      std::cout << "| " << name << " | " << std::fixed << std::setprecision(1) << 1e6 * s.wall << " | "
                << 1e6 * s.cpu << " | " << std::setprecision(0) << 1e9 * s.cpu / nc << " |\n";
    }
  return 0;
}
