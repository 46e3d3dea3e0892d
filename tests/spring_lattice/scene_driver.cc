// Runs a spring-lattice scene like `topofem scene.prm`, for builds without the
// FEM area: the front end's default model ("Stokes") must be registered for it
// to declare its parameters, which subset builds (core;spring_lattice) lack.
#include <deal.II/base/mpi.h>

#include <topofem/core/input_error.h>
#include <topofem/core/model.h>
#include <topofem/core/run_context.h>
#include <topofem/core/scene_file.h>

#include <fstream>
#include <iostream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc != 2)
    {
      std::cerr << "usage: lattice_scene_driver scene.prm\n";
      return 1;
    }
  using namespace topofem;
  dealii::ParameterHandler prm;
  prm.declare_entry("Model", "spring lattice", dealii::Patterns::Selection(ModelRegistry::names_pattern()), "");
  prm.declare_entry("Dimension", "3", dealii::Patterns::Integer(2, 3), "");
  prm.declare_entry("Output directory", "output", dealii::Patterns::DirectoryName(), "");
  ModelRegistry::declare_all_parameters(prm);
  SceneFile scene;
  std::unique_ptr<Model> model;
  try
    {
      scene.read(argv[1], prm);
      model = ModelRegistry::create(prm.get("Model"), prm.get_integer("Dimension"));
      model->parse_parameters(prm);
    }
  catch (const InputError &e)
    {
      std::cerr << "error: " << scene.where(e.entry_path) << e.entry_path << ": " << e.what() << std::endl;
      return 1;
    }
  const std::filesystem::path out = prm.get("Output directory");
  std::filesystem::create_directories(out);
  {
    std::ofstream p(out / "parameters.prm");
    prm.print_parameters(p, dealii::ParameterHandler::ShortPRM);
  }
  try
    {
      RunContext context(MPI_COMM_WORLD, out);
      model->run(context);
    }
  catch (const std::exception &e)
    {
      std::cerr << "error while running: " << e.what() << std::endl;
      return 2;
    }
  return 0;
}
