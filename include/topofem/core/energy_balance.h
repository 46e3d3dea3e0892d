#pragma once
// The energy-balance residual every dynamic model reports: the measured dE/dt over a step
// against the trapezoidal mean of the predicted rates at its two ends, relative to the
// largest of |predicted| and the balance's own terms (so that a balance of large, nearly
// cancelling powers is judged against them).
#include <topofem/core/statistics.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace topofem
{
  inline double
  energy_balance_residual(const double energy, const double previous_energy, const double rate,
                          const double previous_rate, const double dt, const std::initializer_list<double> terms)
  {
    const double measured  = (energy - previous_energy) / dt;
    const double predicted = 0.5 * (previous_rate + rate);
    double       scale     = std::max(std::abs(predicted), 1e-300);
    for (const double t : terms)
      scale = std::max(scale, std::abs(t));
    return std::abs(measured - predicted) / scale;
  }

  // Adds 'Energy balance residual' to the row unless the energy is undefined at this row or the
  // last (a gel's Maxwell energy needs a positive definite conformation), and remembers this row's.
  inline void
  add_energy_balance(Statistics &statistics, const double residual, const bool defined, bool &previous_defined)
  {
    if (defined && previous_defined)
      statistics.add("Energy balance residual", residual);
    previous_defined = defined;
  }
} // namespace topofem
