#pragma once
// A binary file of named vectors of doubles, for checkpoints: the values are
// stored as they are in memory, so a restart reads back exactly what was
// written. Layout: a magic line, then per entry "name\n", "length\n", the raw
// doubles and "\n".
#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace topofem
{
  using NamedVectors = std::map<std::string, std::vector<double>>;

  void
  write_named_vectors(std::ostream &out, const std::string &magic, const NamedVectors &entries);

  // Throws std::runtime_error naming `file` if the magic line differs or an
  // entry is truncated or malformed.
  NamedVectors
  read_named_vectors(std::istream &in, const std::string &magic, const std::string &file);

  // The entry `name`, whose length must be a multiple of `multiple_of`;
  // std::runtime_error naming `file` if it is missing or has another length.
  const std::vector<double> &
  named_vector(const NamedVectors &entries, const std::string &name, const std::string &file,
               std::size_t multiple_of = 1);
} // namespace topofem
