#include <topofem/core/atomic_file.h>

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace topofem
{
  void
  write_file_atomically(const std::filesystem::path             &file,
                        const std::function<void(std::ostream &)> &write)
  {
    const std::filesystem::path temporary =
      file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(::getpid()));
    {
      std::ofstream out(temporary);
      if (!out)
        throw std::runtime_error("cannot write '" + temporary.string() + "'");
      write(out);
      out.flush();
      if (!out)
        throw std::runtime_error("writing '" + temporary.string() + "' failed (disk full?)");
    }
    commit_file(temporary, file);
  }

  void
  commit_file(const std::filesystem::path &temporary, const std::filesystem::path &file)
  {
    std::error_code error;
    std::filesystem::rename(temporary, file, error);
    if (error)
      throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + file.string() +
                               "': " + error.message());
  }
} // namespace topofem
