#include <topofem/core/input_error.h>
#include <topofem/core/input_file.h>

namespace topofem
{
  std::filesystem::path
  find_input_file(std::string name)
  {
    const std::string key = "$TOPOFEM_SOURCE_DIR";
    if (const auto p = name.find(key); p != std::string::npos)
      name.replace(p, key.size(), TOPOFEM_SOURCE_DIR);
    const std::filesystem::path path(name);
    if (path.is_absolute() || std::filesystem::exists(path))
      return path;
    const std::filesystem::path in_source = std::filesystem::path(TOPOFEM_SOURCE_DIR) / path;
    return std::filesystem::exists(in_source) ? in_source : path;
  }

  std::filesystem::path
  existing_input_file(const std::string &entry, const std::string &name)
  {
    if (name.empty())
      throw InputError(entry, "a file name is needed");
    const std::filesystem::path file = find_input_file(name);
    if (!std::filesystem::is_regular_file(file))
      throw InputError(entry, "the file '" + name + "' does not exist (looked in the working directory and in " +
                                TOPOFEM_SOURCE_DIR ")");
    return file;
  }
} // namespace topofem
