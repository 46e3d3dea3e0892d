#include <topofem/core/progress.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <string>

namespace topofem
{
  std::string
  format_duration(const double seconds)
  {
    char buffer[64];
    if (!std::isfinite(seconds))
      return "?";
    if (seconds >= 3600)
      std::snprintf(buffer, sizeof buffer, "%dh%02dm", int(seconds / 3600), int(std::fmod(seconds, 3600) / 60));
    else if (seconds >= 60)
      std::snprintf(buffer, sizeof buffer, "%dm%02ds", int(seconds / 60), int(std::fmod(seconds, 60)));
    else
      std::snprintf(buffer, sizeof buffer, "%.1fs", seconds);
    return buffer;
  }

  Progress::Progress(std::ostream &out, const double start_time, const double end_time,
                     const double seconds_between_lines)
    : out(out)
    , start_time(start_time)
    , end_time(end_time)
    , interval(seconds_between_lines)
    , wall_start(std::chrono::steady_clock::now())
    , last_line(wall_start)
  {}

  double
  Progress::elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }

  void
  Progress::report(const unsigned int step, const double time, const double dt, const bool force)
  {
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - last_line).count() < interval)
      return;
    last_line           = now;
    const double wall   = elapsed();
    double done = (time - start_time) / (end_time - start_time);
    if (budget_last > budget_first)
      done = std::max(done, double(step - budget_first) / (budget_last - budget_first));
    const double remain = done > 0 ? wall * (1 - done) / done : NAN;
    const std::streamsize precision = out.precision(); // restored below: later log lines keep theirs
    out << "  step " << std::setw(6) << step << "  t = " << std::setprecision(5) << std::setw(11)
        << time << "  dt = " << std::setw(11) << dt << "  " << std::setw(5) << std::fixed
        << std::setprecision(1) << 100 * done << "%  elapsed " << format_duration(wall) << "  ETA "
        << format_duration(remain) << std::defaultfloat << std::setprecision(precision) << std::endl;
  }
} // namespace topofem
