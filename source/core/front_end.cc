#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/front_end.h>
#include <topofem/core/input_error.h>
#include <topofem/core/model.h>
#include <topofem/core/progress.h>
#include <topofem/core/run_context.h>
#include <topofem/core/scene_file.h>

#include <cctype>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

namespace topofem
{
  namespace
  {
    void
    declare_top_level(dealii::ParameterHandler &prm)
    {
      // Stokes by default; a build without the FE areas defaults to its first model.
      const auto &models = ModelRegistry::all();
      const std::string default_model =
        models.count("Stokes") || models.empty() ? "Stokes" : models.begin()->first;
      prm.declare_entry("Model",
                        default_model,
                        dealii::Patterns::Selection(ModelRegistry::names_pattern()),
                        "The model to run." + ModelRegistry::documentation());
      prm.declare_entry("Dimension",
                        "2",
                        dealii::Patterns::Integer(2, 3),
                        "Space dimension of the simulation.");
      prm.declare_entry("Output directory",
                        "output",
                        dealii::Patterns::DirectoryName(),
                        "Directory (relative to the working directory) that receives every "
                        "file of the run. Created if needed; files of an earlier run there are "
                        "overwritten.");
      ModelRegistry::declare_all_parameters(prm);
    }

    void
    print_help()
    {
      std::cout
        << "TopoFEM: finite elements for morphogenesis and active matter\n\n"
           "Usage:\n"
           "  topofem scene.prm                    run a scene\n"
           "  mpirun -np N topofem scene.prm       run it on N processes\n"
           "  topofem --validate scene.prm         check a scene without running it\n"
           "  topofem --print-parameters [section] print every parameter (default, allowed\n"
           "                                       values, documentation), or one section\n"
           "                                       such as 'Mesh' or 'Mesh/Box'\n"
           "  topofem --help                       this text\n\n"
           "Models: "
        << ModelRegistry::names_pattern() << "\n";
    }

    // The informative part of an exception's text: deal.II's "Additional information" (without its
    // frame and stack trace), else the whole text.
    std::string
    essential_message(const std::string &what)
    {
      const std::string key = "Additional information:";
      const auto        begin = what.find(key);
      if (begin == std::string::npos)
        return what;
      std::string text = what.substr(begin + key.size());
      if (const auto end = text.find("Stacktrace:"); end != std::string::npos)
        text.erase(end);
      std::string collapsed;
      for (const char c : text)
        if (!std::isspace(static_cast<unsigned char>(c)) || (!collapsed.empty() && collapsed.back() != ' '))
          collapsed += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
      while (!collapsed.empty() && collapsed.back() == ' ')
        collapsed.pop_back();
      return collapsed;
    }

    std::string
    located_message(const InputError &error, const SceneFile &scene)
    {
      const std::string message = error.what();
      // Messages from the scene reader already start with "file:line: ".
      if (error.entry_path.empty() || message.find(".prm:") != std::string::npos)
        return message;
      return scene.where(error.entry_path) + "entry '" + error.entry_path + "': " + message;
    }

    void
    write_run_header(const std::filesystem::path      &directory,
                     const SceneFile                  &scene,
                     const dealii::ParameterHandler   &prm)
    {
      std::filesystem::copy_file(scene.files().front(),
                                 directory / "original.prm",
                                 std::filesystem::copy_options::overwrite_existing);
      std::ofstream text(directory / "parameters.prm");
      prm.print_parameters(text, dealii::ParameterHandler::ShortPRM);
      std::ofstream json(directory / "parameters.json");
      prm.print_parameters(json, dealii::ParameterHandler::JSON);
      if (!text || !json)
        throw std::runtime_error("cannot write the parameters into '" + directory.string() + "'");
    }
  } // namespace

  int
  run_front_end(int argc, char **argv)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool     root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    std::vector<std::string> args(argv + 1, argv + argc);

    dealii::ParameterHandler prm;
    declare_top_level(prm);

    if (args.empty() || args[0] == "--help" || args[0] == "-h")
      {
        if (root)
          print_help();
        return args.empty() ? 1 : 0;
      }
    if (args[0] == "--print-parameters")
      {
        std::ostringstream text;
        if (!print_documented_parameters(prm, text, args.size() > 1 ? args[1] : ""))
          {
            if (root)
              std::cerr << "topofem: there is no parameter section '" << args[1] << "'\n";
            return 1;
          }
        if (root)
          std::cout << text.str();
        return 0;
      }
    const bool validate_only = args[0] == "--validate";
    if (validate_only)
      args.erase(args.begin());
    if (args.size() != 1 || args[0].rfind("--", 0) == 0)
      {
        if (root)
          std::cerr << "topofem: expected one scene file; see 'topofem --help'\n";
        return 1;
      }

    SceneFile              scene;
    std::unique_ptr<Model> model;
    std::string            model_name;
    unsigned int           dim = 2;
    std::filesystem::path  output;
    try
      {
        scene.read(args[0], prm);
        model_name = prm.get("Model");
        dim        = prm.get_integer("Dimension");
        output     = prm.get("Output directory");
        try
          {
            model = ModelRegistry::create(model_name, dim);
          }
        catch (const InputError &e)
          {
            throw InputError("Model", e.what());
          }
        model->parse_parameters(prm);
      }
    catch (const InputError &e)
      {
        if (root)
          std::cerr << "topofem: error: " << located_message(e, scene) << std::endl;
        return 1;
      }
    catch (const std::exception &e)
      {
        // A reader or library call that rejected the input without an InputError
        // (found by benchmarks/fuzz): still a refusal, with what it said.
        if (root)
          std::cerr << "topofem: error: " << args[0] << ": the scene could not be read: " << essential_message(e.what())
                    << std::endl;
        return 1;
      }

    if (validate_only)
      {
        if (root)
          std::cout << args[0] << ": valid (" << model_name << ", " << dim << "D)\n";
        return 0;
      }

    int status = 0;
    try
      {
        if (root)
          {
            std::error_code error;
            std::filesystem::create_directories(output, error);
            if (error || !std::filesystem::is_directory(output))
              throw InputError("Output directory",
                               "cannot create the output directory '" + output.string() + "'");
            write_run_header(output, scene, prm);
          }
      }
    catch (const InputError &e)
      {
        if (root)
          std::cerr << "topofem: error: " << located_message(e, scene) << std::endl;
        status = 1;
      }
    catch (const std::exception &e)
      {
        if (root)
          std::cerr << "topofem: error: " << e.what() << std::endl;
        status = 1;
      }
    // One collective call on every rank: it also lets the other ranks see the
    // directory before they write into it.
    status = dealii::Utilities::MPI::max(status, comm);
    if (status != 0)
      return status;

    const auto start = std::chrono::steady_clock::now();
    try
      {
        RunContext context(comm, output);
        context.log() << "TopoFEM: model '" << model_name << "', " << dim << "D, "
                      << dealii::Utilities::MPI::n_mpi_processes(comm) << " MPI process(es), scene "
                      << args[0] << "\n  output directory: " << output.string() << std::endl;
        model->run(context);
        const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        context.log() << "TopoFEM: finished in " << format_duration(wall) << "; results in "
                      << output.string() << "/";
        if (!context.get_main_result().empty())
          context.log() << " (open " << (output / context.get_main_result()).string() << " first)";
        context.log() << std::endl;
      }
    catch (const InputError &e)
      {
        if (root)
          std::cerr << "topofem: error: " << located_message(e, scene) << std::endl;
        return 1;
      }
    catch (const std::exception &e)
      {
        // Errors raised on one rank only cannot be returned collectively.
        std::cerr << "topofem: error while running: " << e.what() << std::endl;
        if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
          MPI_Abort(comm, 2);
        return 2;
      }
    return 0;
  }
} // namespace topofem
