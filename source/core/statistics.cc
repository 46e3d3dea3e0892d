#include <topofem/core/atomic_file.h>
#include <topofem/core/statistics.h>

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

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
  Statistics::save(std::ostream &out) const
  {
    // One line per column name, then one line per row with a tab between
    // values; an unset value is written as "\x01".
    out << columns.size() << ' ' << rows.size() << '\n';
    for (const std::string &c : columns)
      out << c << '\n';
    for (const auto &row : rows)
      for (std::size_t c = 0; c < columns.size(); ++c)
        {
          const auto it = row.find(columns[c]);
          out << (it == row.end() ? std::string("\x01") : it->second) << (c + 1 < columns.size() ? '\t' : '\n');
        }
  }

  void
  Statistics::restore(std::istream &in)
  {
    std::size_t n_columns = 0, n_rows = 0;
    std::string line;
    if (!(in >> n_columns >> n_rows) || !std::getline(in, line))
      throw std::runtime_error("the statistics table of the checkpoint is unreadable");
    columns.assign(n_columns, "");
    for (std::string &c : columns)
      std::getline(in, c);
    rows.assign(n_rows, {});
    for (auto &row : rows)
      {
        std::getline(in, line);
        std::istringstream values(line);
        for (const std::string &c : columns)
          {
            std::string value;
            std::getline(values, value, '\t');
            if (value != "\x01")
              row[c] = value;
          }
      }
    if (!in)
      throw std::runtime_error("the statistics table of the checkpoint is truncated");
    current.clear();
    rows_written = 0;
    write();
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
