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
} // namespace topofem
