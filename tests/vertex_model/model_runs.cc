// The model through its parameters: every detectable bad input raises an
// InputError naming its entry before anything is written; the same seed gives
// an identical trajectory and another seed a different one (verification.md §C);
// a passive relaxation lowers W monotonically.

#include <deal.II/base/mpi.h>

#include <topofem/core/input_error.h>
#include <topofem/core/run_context.h>
#include <topofem/vertex_model/vertex_model.h>

#include "check.h"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace topofem;
using namespace vm_test;
namespace fs = std::filesystem;

namespace
{
  const std::string organoid_file = std::string(TOPOFEM_SOURCE_DIR) +
                                    "/../shared/reference/topospam/vertex_model/input_files/random/100/random100v3.txt";

  std::unique_ptr<vertex_model::VertexModel>
  make(const std::string &scene, dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Dimension", "3", dealii::Patterns::Integer(2, 3));
    vertex_model::VertexModel::declare_parameters(prm);
    prm.parse_input_from_string(scene);
    auto model = std::make_unique<vertex_model::VertexModel>();
    model->parse_parameters(prm);
    return model;
  }

  // The entry named by the InputError raised for `scene`, or "" if none.
  std::string
  error_entry(const std::string &scene)
  {
    dealii::ParameterHandler prm;
    try
      {
        make(scene, prm);
      }
    catch (const InputError &e)
      {
        std::cout << "    (" << e.entry_path << ": " << std::string(e.what()).substr(0, 110) << ")\n";
        return e.entry_path;
      }
    return "";
  }

  std::string
  noisy_scene(unsigned int seed, double end_time = 20, const std::string &source = "")
  {
    if (!source.empty())
      return "subsection Vertex model\n"
             " subsection Initial tissue\n  set Source = checkpoint\n  set File name = " + source + "\n end\n"
             " subsection Activity\n  set Traction = 0.05\n end\n"
             " subsection Polarity\n  set Alignment rate = 0.01\n  set Rotational diffusion = 0.01\n"
             "  set Seed = " + std::to_string(seed) + "\n end\n"
             " subsection T1 transitions\n  set Cutoff length = 0.1\n  set Opening length = 0.12\n end\n"
             " subsection Time stepping\n  set End time = " + std::to_string(end_time) + "\n end\n"
             " subsection Output\n  set Frame interval = 10\n  set Plots = false\n end\n"
             "end\n";
    return "subsection Vertex model\n"
           " subsection Initial tissue\n  set Source = TopoSPAM file\n  set File name = " + organoid_file + "\n end\n"
           " subsection Activity\n  set Traction = 0.05\n end\n"
           " subsection Polarity\n  set Alignment rate = 0.01\n  set Rotational diffusion = 0.01\n"
           "  set Seed = " + std::to_string(seed) + "\n end\n"
           " subsection T1 transitions\n  set Cutoff length = 0.1\n  set Opening length = 0.12\n end\n"
           " subsection Time stepping\n  set End time = " + std::to_string(end_time) + "\n end\n"
           " subsection Output\n  set Frame interval = 20\n  set Plots = false\n end\n"
           "end\n";
  }

  std::string
  text_of(const fs::path &file)
  {
    std::ifstream      in(file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::string
  run(const std::string &scene, const fs::path &dir)
  {
    fs::remove_all(dir);
    fs::create_directories(dir);
    dealii::ParameterHandler prm;
    auto                     model = make(scene, prm);
    {
      RunContext context(MPI_COMM_WORLD, dir);
      model->run(context);
    }
    return text_of(dir / "frames/tissue_00001.vtp");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        vm = "Vertex model/";

  std::cout << "Bad input is reported with its entry:\n";
  check("Dimension = 2", error_entry("set Dimension = 2\n") == "Dimension");
  check("missing tissue file",
        error_entry("subsection Vertex model\n subsection Initial tissue\n  set Source = TopoSPAM file\n"
                    "  set File name = no/such/file.txt\n end\nend\n") == vm + "Initial tissue/File name");
  {
    const fs::path bad = fs::temp_directory_path() / "topofem_vm_short.txt";
    std::ofstream(bad) << "10\n3\n1 1 1\n1 -1 -1\n-1 1 -1\n";
    check("file with fewer cells than announced",
          error_entry("subsection Vertex model\n subsection Initial tissue\n  set Source = TopoSPAM file\n"
                      "  set File name = " + bad.string() + "\n end\nend\n") == vm + "Initial tissue/File name");
  }
  check("opening length below the cutoff",
        error_entry("subsection Vertex model\n subsection T1 transitions\n  set Cutoff length = 0.1\n"
                    "  set Opening length = 0.05\n end\nend\n") == vm + "T1 transitions/Opening length");
  check("lumen term with the sphere constraint",
        error_entry("subsection Vertex model\n subsection Mechanics\n  set Lumen stiffness = 1\n end\nend\n") ==
          vm + "Mechanics/Lumen stiffness");
  check("open tissue on the sphere",
        error_entry("subsection Vertex model\n subsection Initial tissue\n  set Source = regular polygon\n end\nend\n") ==
          vm + "Mechanics/Sphere constraint");
  check("bad polarity expression",
        error_entry("subsection Vertex model\n subsection Polarity\n  set Initial polarity = expression\n"
                    "  set Expression = x; y\n end\nend\n") == vm + "Polarity/Expression");
  check("zero friction", error_entry("subsection Vertex model\n subsection Mechanics\n  set Friction = 0\n end\nend\n") ==
                           vm + "Mechanics/Friction");
  check("a valid scene raises nothing", error_entry(noisy_scene(1)).empty());

  std::cout << "Reproducibility (noise, alignment, traction, T1 transitions):\n";
  const fs::path tmp = fs::temp_directory_path() / "topofem_vm_runs";
  const std::string a = run(noisy_scene(7), tmp / "a"), b = run(noisy_scene(7), tmp / "b"),
                    c = run(noisy_scene(8), tmp / "c");
  check("the final frame exists", a.size() > 1000);
  check("same seed -> identical final frame", a == b);
  check("different seed -> different final frame", a != c);

  std::cout << "Checkpoint and restart:\n";
  run(noisy_scene(7, 10), tmp / "half");
  run(noisy_scene(7, 20, (tmp / "half" / "checkpoint.txt").string()), tmp / "restarted");
  const std::string full = text_of(tmp / "a" / "checkpoint.txt"), restarted = text_of(tmp / "restarted" / "checkpoint.txt");
  check("checkpoint written", full.size() > 1000);
  check("run to 10 + restart to 20 == run to 20 (bit for bit, noise and T1s included)", full == restarted);

  std::cout << "Passive relaxation:\n";
  {
    const fs::path dir = tmp / "relax";
    run("subsection Vertex model\n set Run mode = relaxation\n"
        " subsection Initial tissue\n  set Source = TopoSPAM file\n  set File name = " + organoid_file + "\n end\n"
        " subsection Mechanics\n  set Bond tension = 0.3\n  set Perimeter stiffness = 0.02\n end\n"
        " subsection Relaxation\n  set Maximum iterations = 3000\n end\n subsection Output\n  set Plots = false\n end\nend\n", dir);
    std::ifstream in(dir / "statistics");
    std::vector<double> energy;
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#')
        {
          std::istringstream s(line);
          double             iteration, W;
          s >> iteration >> W;
          energy.push_back(W);
        }
    bool monotone = energy.size() > 3;
    for (std::size_t i = 1; i < energy.size(); ++i)
      monotone = monotone && energy[i] <= energy[i - 1];
    check("W non-increasing over the relaxation", monotone,
          std::to_string(energy.size()) + " rows, W " + std::to_string(energy.front()) + " -> " +
            std::to_string(energy.back()));
  }
  return result();
}
