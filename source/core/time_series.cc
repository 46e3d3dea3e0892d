#include <topofem/core/atomic_file.h>
#include <topofem/core/time_series.h>

#include <iomanip>

namespace topofem
{
  TimeSeriesIndex::TimeSeriesIndex(const std::filesystem::path &pvd_file)
    : pvd_file(pvd_file)
  {}

  void
  TimeSeriesIndex::add_frame(const double time, const std::string &file)
  {
    entries.emplace_back(time, file);
    write();
  }

  void
  TimeSeriesIndex::restore(const std::vector<std::pair<double, std::string>> &frames)
  {
    entries = frames;
    write();
  }

  void
  TimeSeriesIndex::write() const
  {
    write_file_atomically(pvd_file, [&](std::ostream &out) {
      out << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          << "  <Collection>\n";
      for (const auto &[t, f] : entries)
        out << "    <DataSet timestep=\"" << std::setprecision(12) << t
            << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
      out << "  </Collection>\n</VTKFile>\n";
    });
  }
} // namespace topofem
