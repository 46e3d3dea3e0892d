// Shared by the reader harnesses (fuzz_*.cc next to this file, built and run by run.sh):
// the fuzzer's bytes become one or more files in a directory of this process, named as the
// reader expects, and the reader runs on them. Each harness catches only the error type its
// reader documents; any other exception escapes and libFuzzer reports it as a crash, like an
// abort, a sanitizer report or a hang.
//
// Input layout: an optional first line "#name" picks the file name (its extension selects the
// format) among the harness's choices, e.g. "#off"; then the file's bytes. Harnesses that read
// several files split the rest at lines "----8<----".
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace topofem::fuzz
{
  // A fresh directory for this process (removed when the harness starts again).
  inline const std::filesystem::path &
  work_directory()
  {
    static const std::filesystem::path work = [] {
      const auto d = std::filesystem::temp_directory_path() / ("topofem_fuzz_" + std::to_string(::getpid()));
      std::filesystem::remove_all(d);
      std::filesystem::create_directories(d);
      return d;
    }();
    return work;
  }

  inline std::filesystem::path
  write_file(const std::string &name, const std::string &contents)
  {
    const std::filesystem::path file = work_directory() / name;
    std::ofstream(file, std::ios::binary).write(contents.data(), contents.size());
    return file;
  }

  struct Input
  {
    std::string              choice; // one of the choices (the first if the input names none)
    std::vector<std::string> parts;  // at least one, possibly empty
  };

  // Splits the input as described above; an unknown "#name" picks a choice by its length.
  inline Input
  split_input(const std::uint8_t *data, std::size_t size, const std::vector<std::string> &choices)
  {
    std::string text(reinterpret_cast<const char *>(data), size);
    Input       input{choices.empty() ? std::string() : choices.front(), {}};
    if (!choices.empty() && !text.empty() && text[0] == '#')
      {
        const std::size_t end  = text.find('\n');
        const std::string name = text.substr(1, end == std::string::npos ? std::string::npos : end - 1);
        input.choice           = choices[name.size() % choices.size()];
        for (const std::string &c : choices)
          if (c == name)
            input.choice = c;
        text.erase(0, end == std::string::npos ? text.size() : end + 1);
      }
    const std::string cut = "----8<----\n";
    for (std::size_t at; (at = text.find(cut)) != std::string::npos; text.erase(0, at + cut.size()))
      input.parts.push_back(text.substr(0, at));
    input.parts.push_back(text);
    return input;
  }
} // namespace topofem::fuzz
