#pragma once
// Reads a scene (.prm) into a ParameterHandler with full error reporting: every
// entry remembers its file and line, unknown entries and subsections get the
// closest declared names as suggestions, pattern violations say what is allowed,
// and `include other.prm` (relative to the including file) is expanded.
#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace topofem
{
  class SceneFile
  {
  public:
    struct Location
    {
      std::string file;
      unsigned int line = 0;
    };

    // Reads `file` and sets every entry in `prm`, whose entries must all be
    // declared. Throws InputError with a complete message on any problem.
    void
    read(const std::filesystem::path &file, dealii::ParameterHandler &prm);

    // Where an entry ("Subsection/Entry") was set, if it was.
    const Location *
    location(const std::string &entry_path) const;

    // "file:line: " for an entry set in the scene, "file: " otherwise.
    std::string
    where(const std::string &entry_path) const;

    // All files read (the scene and its includes), in order.
    const std::vector<std::filesystem::path> &
    files() const
    {
      return files_read;
    }

  private:
    struct Entry
    {
      std::vector<std::string> subsections;
      std::string              name, value;
      Location                 where;
    };

    void
    parse(const std::filesystem::path &file,
          std::vector<std::string>    &subsections,
          std::vector<Entry>          &entries,
          unsigned int                 include_depth);

    std::filesystem::path                 main_file;
    std::vector<std::filesystem::path>    files_read;
    std::map<std::string, Location>       locations;
  };

  // Prints every declared parameter (or those of the subsection `section`, e.g.
  // "Mesh/Box") as a valid .prm with each entry's documentation and allowed
  // values. Returns false if there is no such subsection.
  bool
  print_documented_parameters(const dealii::ParameterHandler &prm,
                              std::ostream                   &out,
                              const std::string              &section = "");

  // Joins subsection names and an entry name with '/'.
  std::string
  entry_path(const std::vector<std::string> &subsections, const std::string &name);

  // Levenshtein distance, for suggestions.
  unsigned int
  edit_distance(const std::string &a, const std::string &b);
} // namespace topofem
