#pragma once
// Files are written under a temporary name and renamed into place, so that a
// crash never leaves a truncated file behind under the real name.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace topofem
{
  // Calls write(stream) on a temporary file next to `file`, then renames it to
  // `file`. Throws std::runtime_error if the file cannot be written.
  void
  write_file_atomically(const std::filesystem::path           &file,
                        const std::function<void(std::ostream &)> &write);

  // Renames a finished temporary file into place (same directory).
  void
  commit_file(const std::filesystem::path &temporary, const std::filesystem::path &file);
} // namespace topofem
