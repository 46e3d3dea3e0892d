#pragma once
// A uniform random number in [-1, 1] that depends only on a seed and a
// position (rounded to 1e-9): the same node gets the same number whatever the
// partition, so runs on any number of processes agree.
#include <deal.II/base/point.h>

#include <cmath>
#include <functional>
#include <random>

namespace topofem
{
  template <int dim>
  inline double
  seeded_uniform(const unsigned int seed, const dealii::Point<dim> &x)
  {
    std::size_t key = seed;
    for (unsigned int d = 0; d < dim; ++d)
      key = key * 1000003u ^ std::hash<long long>()(std::llround(x[d] * 1e9));
    std::mt19937_64 generator(key);
    return std::uniform_real_distribution<double>(-1, 1)(generator);
  }
} // namespace topofem
