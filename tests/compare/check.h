#pragma once
// Assertions of the compare tests: each prints what it checked, and main
// returns the number of failures.
#include <cmath>
#include <iostream>
#include <string>

namespace compare_test
{
  inline int failures = 0;

  inline void
  check(bool ok, const std::string &what)
  {
    std::cout << (ok ? "  ok    " : "  FAIL  ") << what << std::endl;
    failures += !ok;
  }

  inline void
  check_close(double value, double expected, double tolerance, const std::string &what)
  {
    const bool ok = std::abs(value - expected) <= tolerance;
    check(ok, what + ": " + std::to_string(value) + " vs " + std::to_string(expected) + " (tolerance " +
                std::to_string(tolerance) + ")");
  }

  // Runs `f`; passes if it throws an exception whose message contains every `expect`.
  template <typename F>
  void
  check_throws(F &&f, std::initializer_list<std::string> expect, const std::string &what)
  {
    try
      {
        f();
      }
    catch (const std::exception &e)
      {
        const std::string message = e.what();
        bool              ok      = true;
        for (const auto &s : expect)
          ok = ok && message.find(s) != std::string::npos;
        check(ok, what + (ok ? "" : " (message: " + message + ")"));
        return;
      }
    check(false, what + " (no exception)");
  }
} // namespace compare_test
