#pragma once
// muparser expressions from a scene: scalar or vector ("a; b; c") functions of
// x, y (, z) and t, with pi and e defined. A bad expression is an InputError
// naming the entry.
#include <deal.II/base/function_parser.h>
#include <deal.II/base/point.h>

#include <map>
#include <memory>
#include <string>

namespace topofem
{
  // `constants` adds named numbers (e.g. a model's parameters) to pi and e.
  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_expression(const std::string                   &entry,
                   const std::string                   &text,
                   unsigned int                         n_components,
                   const std::map<std::string, double> &constants = {});

  // The first n of the ';'-separated expressions in text, so that 2D scenes may
  // keep 3-component defaults.
  std::string
  first_components(const std::string &text, unsigned int n);

  // Splits "a; b; c" at ';' and trims the parts.
  std::vector<std::string>
  split_list(const std::string &text, char separator);

  // "0, 1, 2" -> {0, 1, 2}; InputError naming `entry` if an id is not an integer in [0, 255].
  std::vector<unsigned int>
  parse_boundary_ids(const std::string &entry, const std::string &text);

  // "1, 2 [, 3]" -> a point; InputError naming `entry` unless there are dim numbers.
  template <int dim>
  dealii::Point<dim>
  parse_point(const std::string &entry, const std::string &text);
} // namespace topofem
