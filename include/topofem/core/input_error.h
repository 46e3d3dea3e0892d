#pragma once
// An error in the user's input (scene file, mesh or data file). Carries the
// parameter entry it concerns so that the front end can name the file and line.
#include <stdexcept>
#include <string>

namespace topofem
{
  class InputError : public std::runtime_error
  {
  public:
    // entry_path: "Subsection/Sub/Entry name", or empty if the error is not
    // about a single entry (e.g. a syntax error that already names its line).
    InputError(const std::string &entry_path, const std::string &message)
      : std::runtime_error(message)
      , entry_path(entry_path)
    {}

    const std::string entry_path;
  };
} // namespace topofem
