// libFuzzer target for the scene-file front end (SceneFile::read: lines, subsections, includes,
// suggestions, values against their patterns), with every parameter TopoFEM declares.
// The declarations come from a run's parameters.json (TOPOFEM_FUZZ_DECLARATIONS): each entry is
// declared again with its default and with its pattern rebuilt by Patterns::pattern_factory, so the
// harness needs only the core's reader and deal.II, built with clang's coverage instrumentation.
// An input may be rejected only with an InputError; anything else (another exception, a crash, a
// sanitizer report) is a bug. Built and run by benchmarks/fuzz/run.sh.
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <topofem/core/input_error.h>
#include <topofem/core/scene_file.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
  struct Declaration
  {
    std::vector<std::string>                        path; // subsections, then the entry name
    std::string                                     default_value;
    std::unique_ptr<dealii::Patterns::PatternBase>  pattern;
  };

  std::vector<Declaration> declarations;
  std::filesystem::path    work;

  void
  collect(const boost::property_tree::ptree &tree, std::vector<std::string> &path)
  {
    for (const auto &[key, child] : tree)
      {
        path.push_back(key); // parameters.json keys are the plain names
        if (child.count("value") && child.count("pattern_description"))
          {
            auto pattern = dealii::Patterns::pattern_factory(child.get<std::string>("pattern_description"));
            declarations.push_back({path, child.get<std::string>("default_value"), std::move(pattern)});
          }
        else
          collect(child, path);
        path.pop_back();
      }
  }

  void
  declare(dealii::ParameterHandler &prm)
  {
    for (const Declaration &d : declarations)
      {
        for (std::size_t i = 0; i + 1 < d.path.size(); ++i)
          prm.enter_subsection(d.path[i]);
        prm.declare_entry(d.path.back(), d.default_value, *d.pattern);
        for (std::size_t i = 0; i + 1 < d.path.size(); ++i)
          prm.leave_subsection();
      }
  }
} // namespace

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  const char *file = std::getenv("TOPOFEM_FUZZ_DECLARATIONS");
  if (!file)
    {
      std::cerr << "set TOPOFEM_FUZZ_DECLARATIONS to a run's parameters.json\n";
      std::exit(2);
    }
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(file, tree);
  std::vector<std::string> path;
  collect(tree, path);
  work = std::filesystem::temp_directory_path() / ("topofem_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(work);
  // A file for `include` lines to find, and one that includes itself.
  std::ofstream(work / "other.prm") << "set Dimension = 3\n";
  std::ofstream(work / "self.prm") << "include self.prm\n";
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const std::filesystem::path scene = work / "scene.prm";
  std::ofstream(scene, std::ios::binary).write(reinterpret_cast<const char *>(data), size);
  dealii::ParameterHandler prm;
  declare(prm);
  try
    {
      topofem::SceneFile().read(scene, prm);
    }
  catch (const topofem::InputError &)
    {
      // the documented way to reject input
    }
  return 0;
}
