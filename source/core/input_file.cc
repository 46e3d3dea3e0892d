#include <topofem/core/input_error.h>
#include <topofem/core/input_file.h>

#include <cctype>
#include <fstream>
#include <sstream>

namespace topofem
{
  std::filesystem::path
  find_input_file(std::string name)
  {
    const std::string key = "$TOPOFEM_SOURCE_DIR";
    if (const auto p = name.find(key); p != std::string::npos)
      name.replace(p, key.size(), TOPOFEM_SOURCE_DIR);
    const std::filesystem::path path(name);
    if (path.is_absolute() || path_exists(path))
      return path;
    const std::filesystem::path in_source = std::filesystem::path(TOPOFEM_SOURCE_DIR) / path;
    return path_exists(in_source) ? in_source : path;
  }

  std::filesystem::path
  existing_input_file(const std::string &entry, const std::string &name)
  {
    if (name.empty())
      throw InputError(entry, "a file name is needed");
    const std::filesystem::path file = find_input_file(name);
    if (!is_file(file))
      throw InputError(entry, "the file '" + name + "' does not exist (looked in the working directory and in " +
                                TOPOFEM_SOURCE_DIR ")");
    return file;
  }

  bool
  path_exists(const std::filesystem::path &path) noexcept
  {
    std::error_code error;
    return std::filesystem::exists(path, error);
  }

  bool
  is_file(const std::filesystem::path &path) noexcept
  {
    std::error_code error;
    return std::filesystem::is_regular_file(path, error);
  }

  std::string
  ply_header_problem(const std::filesystem::path &file)
  {
    std::string extension = file.extension().string();
    for (char &c : extension)
      c = std::tolower(static_cast<unsigned char>(c));
    if (extension != ".ply")
      return "";
    std::ifstream in(file, std::ios::binary);
    bool          element = false;
    unsigned int  number  = 0;
    // As CGAL reads the header: the first word of each line after the first two.
    for (std::string line, word; std::getline(in, line);)
      {
        std::istringstream words(line);
        if (++number <= 2 || !(words >> word))
          continue;
        std::string type;
        std::size_t count;
        if (word == "end_header")
          break;
        if (word == "element" && words >> type >> count)
          element = true;
        else if (word == "property" && !element)
          return file.string() + ":" + std::to_string(number) + ": a PLY 'property' before any 'element' line";
      }
    return "";
  }
} // namespace topofem
