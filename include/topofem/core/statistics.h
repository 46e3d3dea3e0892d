#pragma once
// The statistics table of a run: one row per step or cycle, named columns, kept
// on disk after every row (written atomically) so a killed run loses nothing.
#include <chrono>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace topofem
{
  class Statistics
  {
  public:
    // Rank 0 writes; other ranks keep the table in memory only.
    Statistics(const std::filesystem::path &file, bool writes);

    // Sets a column of the current row. Columns appear in the order first set.
    void
    add(const std::string &column, double value);
    void
    add(const std::string &column, const std::string &value);

    // Closes the current row and rewrites the file.
    // Completes a row. The file is rewritten (atomically) at most once per
    // second of wall time, so that long runs do not spend their time on it.
    void
    end_row();

    // Writes the file now, with every completed row.
    void
    flush() const;

    ~Statistics();

    // Writes the table also as CSV (header line, comma-separated).
    void
    write_csv(const std::filesystem::path &file) const;

    std::size_t
    n_rows() const
    {
      return rows.size();
    }

    // The columns and finished rows as text, and back (for checkpoints: a
    // restarted run continues the same table). restore() replaces the table.
    void
    save(std::ostream &out) const;
    void
    restore(std::istream &in);

    // Value of a column in a finished row (empty string if unset).
    std::string
    value(std::size_t row, const std::string &column) const;

  private:
    void
    write() const;

    std::filesystem::path                           file;
    bool                                            writes;
    std::vector<std::string>                        columns;
    std::vector<std::map<std::string, std::string>> rows;
    std::map<std::string, std::string>              current;
    mutable std::chrono::steady_clock::time_point   last_write{};
    mutable std::size_t                             rows_written = 0;
  };
} // namespace topofem
