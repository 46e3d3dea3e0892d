#pragma once
// Progress lines for long runs: step, time, dt and the estimated time left,
// printed at most every few seconds of wall time.
#include <chrono>
#include <ostream>

namespace topofem
{
  class Progress
  {
  public:
    // end_time: the model time at which the run stops (for the ETA).
    Progress(std::ostream &out, double start_time, double end_time, double seconds_between_lines = 2.0);

    // Call after each step; prints if enough wall time has passed (or if forced).
    void
    report(unsigned int step, double time, double dt, bool force = false);

    // A step budget as well: the run stops at last_step if that comes first,
    // so the progress is the larger of the time and the step fractions.
    void
    set_step_budget(unsigned int first_step, unsigned int last_step)
    {
      budget_first = first_step;
      budget_last  = last_step;
    }

    // Wall seconds since construction.
    double
    elapsed() const;

  private:
    std::ostream                         &out;
    double                                start_time, end_time, interval;
    unsigned int                          budget_first = 0, budget_last = 0; // none if equal
    std::chrono::steady_clock::time_point wall_start, last_line;
  };

  // "1h02m", "3m05s", "12.3s"
  std::string
  format_duration(double seconds);
} // namespace topofem
