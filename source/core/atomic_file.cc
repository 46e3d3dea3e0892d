#include <topofem/core/atomic_file.h>

#include <cerrno>
#include <cstring>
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
    // errno names the cause: "File too large", "No space left on device", ...
    auto cause = []() { return std::string(errno != 0 ? std::strerror(errno) : "unknown error"); };
    {
      errno = 0;
      std::ofstream out(temporary);
      if (!out)
        throw std::runtime_error("cannot write '" + temporary.string() + "': " + cause());
      write(out);
      out.close();
      if (!out)
        {
          const std::string why = cause();
          std::error_code   ignored;
          std::filesystem::remove(temporary, ignored); // a truncated file helps no one
          throw std::runtime_error("writing '" + file.string() + "' failed: " + why +
                                   " (the disk is full, a quota or file size limit is reached, or the "
                                   "directory is not writable)");
        }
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
