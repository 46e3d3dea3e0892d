#include <topofem/core/atomic_file.h>
#include <topofem/core/statistics.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace topofem
{
  Statistics::Statistics(const std::filesystem::path &file, const bool writes)
    : file(file)
    , writes(writes)
  {}

  void
  Statistics::add(const std::string &column, const double value)
  {
    std::ostringstream s;
    s << std::setprecision(10) << value;
    add(column, s.str());
  }

  void
  Statistics::add(const std::string &column, const std::string &value)
  {
    if (std::find(columns.begin(), columns.end(), column) == columns.end())
      columns.push_back(column);
    current[column] = value;
  }

  void
  Statistics::end_row()
  {
    rows.push_back(current);
    current.clear();
    if (std::chrono::steady_clock::now() - last_write > std::chrono::seconds(1))
      write();
  }

  void
  Statistics::flush() const
  {
    if (rows_written != rows.size())
      write();
  }

  Statistics::~Statistics()
  {
    flush();
  }

  std::string
  Statistics::value(const std::size_t row, const std::string &column) const
  {
    const auto it = rows.at(row).find(column);
    return it == rows.at(row).end() ? "" : it->second;
  }

  void
  Statistics::write() const
  {
    if (!writes)
      return;
    last_write   = std::chrono::steady_clock::now();
    rows_written = rows.size();
    write_file_atomically(file, [&](std::ostream &out) {
      for (std::size_t c = 0; c < columns.size(); ++c)
        out << "# " << c + 1 << ": " << columns[c] << '\n';
      for (const auto &row : rows)
        {
          for (std::size_t c = 0; c < columns.size(); ++c)
            {
              const auto it = row.find(columns[c]);
              out << (c ? " " : "") << (it == row.end() ? "nan" : it->second);
            }
          out << '\n';
        }
    });
  }

  void
  Statistics::write_csv(const std::filesystem::path &csv) const
  {
    if (!writes)
      return;
    write_file_atomically(csv, [&](std::ostream &out) {
      for (std::size_t c = 0; c < columns.size(); ++c)
        out << (c ? "," : "") << columns[c];
      out << '\n';
      for (const auto &row : rows)
        {
          for (std::size_t c = 0; c < columns.size(); ++c)
            {
              const auto it = row.find(columns[c]);
              out << (c ? "," : "") << (it == row.end() ? "" : it->second);
            }
          out << '\n';
        }
    });
  }
} // namespace topofem
