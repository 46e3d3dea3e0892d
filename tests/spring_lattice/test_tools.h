#pragma once
// Minimal assertions for the spring-lattice unit tests: each check prints the
// measured value next to the expected one and the test fails at the end.
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace lattice_test
{
  inline int &
  failures()
  {
    static int n = 0;
    return n;
  }

  // |measured - expected| <= tolerance
  inline void
  check_close(const std::string &what, double measured, double expected, double tolerance)
  {
    const bool ok = std::abs(measured - expected) <= tolerance;
    std::cout << (ok ? "  ok   " : "  FAIL ") << what << ": measured " << measured << ", expected "
              << expected << " +- " << tolerance << std::endl;
    if (!ok)
      ++failures();
  }

  inline void
  check_below(const std::string &what, double measured, double bound)
  {
    const bool ok = measured <= bound;
    std::cout << (ok ? "  ok   " : "  FAIL ") << what << ": measured " << measured << ", bound "
              << bound << std::endl;
    if (!ok)
      ++failures();
  }

  inline void
  check(const std::string &what, bool ok)
  {
    std::cout << (ok ? "  ok   " : "  FAIL ") << what << std::endl;
    if (!ok)
      ++failures();
  }

  inline int
  result()
  {
    std::cout << (failures() == 0 ? "PASSED" : "FAILED") << " (" << failures() << " failure(s))"
              << std::endl;
    return failures() == 0 ? 0 : 1;
  }
} // namespace lattice_test
