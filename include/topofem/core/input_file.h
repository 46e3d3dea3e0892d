#pragma once
// Where a data file named in a scene is looked for: as given (absolute, or
// relative to the working directory), then relative to TopoFEM's source
// directory; "$TOPOFEM_SOURCE_DIR" in the name is replaced by the latter.
#include <filesystem>
#include <string>

namespace topofem
{
  std::filesystem::path
  find_input_file(std::string name);

  // find_input_file, or an InputError on `entry` that names the file and
  // where it was looked for ("a file name is needed" for an empty name).
  std::filesystem::path
  existing_input_file(const std::string &entry, const std::string &name);

  // std::filesystem::exists / is_regular_file that never throw: a name the
  // system rejects (too long, say) is a file that does not exist.
  bool
  path_exists(const std::filesystem::path &path) noexcept;
  bool
  is_file(const std::filesystem::path &path) noexcept;

  // For CGAL's readers of polygon meshes: "" if `file` is not a .ply file or its header is one
  // CGAL 5.5 reads safely, else what is wrong, naming the file and line. (Its PLY reader indexes an
  // empty list when a "property" line comes before every "element" line: found by benchmarks/fuzz.)
  std::string
  ply_header_problem(const std::filesystem::path &file);
} // namespace topofem
