#pragma once
// Minimal assertions for the vertex-model tests: print what was measured and
// what theory says, count failures, exit non-zero at the end.

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace vm_test
{
  inline int failures = 0;

  // |measured - expected| <= tolerance (absolute).
  inline void
  check_close(const std::string &what, double measured, double expected, double tolerance)
  {
    const bool ok = std::abs(measured - expected) <= tolerance && std::isfinite(measured);
    std::cout << (ok ? "  ok    " : "  FAIL  ") << what << ": measured " << measured << ", expected "
              << expected << " +- " << tolerance << '\n';
    failures += !ok;
  }

  // |measured/expected - 1| <= relative.
  inline void
  check_relative(const std::string &what, double measured, double expected, double relative)
  {
    check_close(what, measured, expected, std::abs(expected) * relative);
  }

  inline void
  check(const std::string &what, bool condition, const std::string &detail = "")
  {
    std::cout << (condition ? "  ok    " : "  FAIL  ") << what << (detail.empty() ? "" : ": ")
              << detail << '\n';
    failures += !condition;
  }

  inline int
  result()
  {
    std::cout << (failures ? std::to_string(failures) + " check(s) FAILED" : "all checks passed") << '\n';
    return failures ? EXIT_FAILURE : EXIT_SUCCESS;
  }
} // namespace vm_test
