#pragma once
// The ParaView index of a time series (.pvd): one entry per written frame,
// rewritten atomically after each frame so it only names complete files.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace topofem
{
  class TimeSeriesIndex
  {
  public:
    explicit TimeSeriesIndex(const std::filesystem::path &pvd_file);

    // file: path relative to the directory of the .pvd file.
    void
    add_frame(double time, const std::string &file);

    // Replaces the entries (a restarted run continues the series) and rewrites the file.
    void
    restore(const std::vector<std::pair<double, std::string>> &frames);

    const std::vector<std::pair<double, std::string>> &
    frames() const
    {
      return entries;
    }

  private:
    void
    write() const;

    std::filesystem::path                        pvd_file;
    std::vector<std::pair<double, std::string>> entries;
  };
} // namespace topofem
