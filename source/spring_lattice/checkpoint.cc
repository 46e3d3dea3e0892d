#include <topofem/core/atomic_file.h>
#include <topofem/core/named_vectors.h>
#include <topofem/spring_lattice/checkpoint.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace topofem::spring_lattice
{
  namespace
  {
    const char *const lattice_magic = "topofem-spring-lattice-checkpoint 1";

    std::ifstream
    open(const std::filesystem::path &file)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        throw std::runtime_error("cannot read the checkpoint file " + file.string());
      return in;
    }
  } // namespace

  void
  write_checkpoint(const std::filesystem::path &directory, const LatticeCheckpoint &c)
  {
    write_file_atomically(directory / "lattice.bin", [&](std::ostream &out) {
      write_named_vectors(out, lattice_magic,
                          {{"stage", {double(c.stage), double(c.total_iterations)}},
                           {"rest lengths", c.rest_lengths},
                           {"history", history_to_vector(c.history)}});
    });
    write_file_atomically(directory / "relaxation.bin", [&](std::ostream &out) { c.relaxation.write(out); });
    write_file_atomically(directory / "frames.txt", [&](std::ostream &out) {
      out << std::setprecision(17);
      for (const auto &[time, file] : c.frames)
        out << time << '\t' << file << '\n';
    });
    write_file_atomically(directory / "statistics.txt", [&](std::ostream &out) { out << c.statistics; });
  }

  LatticeCheckpoint
  read_checkpoint(const std::filesystem::path &directory)
  {
    LatticeCheckpoint c;
    {
      const std::string file    = (directory / "lattice.bin").string();
      std::ifstream     in      = open(file);
      const auto        entries = read_named_vectors(in, lattice_magic, file);
      const auto       &stage   = named_vector(entries, "stage", file);
      if (stage.size() != 2)
        throw std::runtime_error(file + ": no valid entry 'stage'");
      c.stage            = static_cast<unsigned int>(stage[0]);
      c.total_iterations = static_cast<unsigned int>(stage[1]);
      c.rest_lengths     = named_vector(entries, "rest lengths", file);
      c.history          = history_from_vector(named_vector(entries, "history", file, 6));
    }
    {
      const std::string file = (directory / "relaxation.bin").string();
      std::ifstream     in   = open(file);
      c.relaxation.read(in, file);
    }
    {
      std::ifstream in = open(directory / "frames.txt");
      for (std::string line; std::getline(in, line);)
        {
          const auto   tab  = line.find('\t');
          char        *end  = nullptr;
          const double time = std::strtod(line.c_str(), &end);
          if (tab == std::string::npos || end != line.c_str() + tab)
            throw std::runtime_error((directory / "frames.txt").string() + ": malformed line '" + line + "'");
          c.frames.emplace_back(time, line.substr(tab + 1));
        }
    }
    std::ostringstream statistics;
    statistics << open(directory / "statistics.txt").rdbuf();
    c.statistics = statistics.str();
    return c;
  }
} // namespace topofem::spring_lattice
