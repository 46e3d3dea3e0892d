#include <deal.II/lac/vector.h>
#include <topofem/core/input_error.h>
#include <topofem/fem/expression.h>

#include <iostream>
#include <map>
#include <sstream>

namespace topofem
{
  std::vector<std::string>
  split_list(const std::string &text, const char separator)
  {
    std::vector<std::string> parts;
    std::stringstream        in(text);
    for (std::string part; std::getline(in, part, separator);)
      {
        const auto b = part.find_first_not_of(" \t");
        const auto e = part.find_last_not_of(" \t");
        parts.push_back(b == std::string::npos ? "" : part.substr(b, e - b + 1));
      }
    if (parts.size() == 1 && parts[0].empty())
      parts.clear();
    return parts;
  }

  std::string
  first_components(const std::string &text, const unsigned int n)
  {
    const auto parts = split_list(text, ';');
    if (parts.size() <= n)
      return text;
    std::string s;
    for (unsigned int i = 0; i < n; ++i)
      s += (i ? "; " : "") + parts[i];
    return s;
  }

  std::vector<unsigned int>
  parse_boundary_ids(const std::string &entry, const std::string &text)
  {
    std::vector<unsigned int> ids;
    for (const std::string &s : split_list(text, ','))
      {
        std::size_t used = 0;
        int         id   = -1;
        try
          {
            id = std::stoi(s, &used);
          }
        catch (...)
          {}
        if (used != s.size() || id < 0 || id > 255)
          throw InputError(entry, "'" + s + "' is not a boundary id (an integer 0..255)");
        ids.push_back(id);
      }
    return ids;
  }

  template <int dim>
  dealii::Point<dim>
  parse_point(const std::string &entry, const std::string &text)
  {
    const std::vector<std::string> parts = split_list(text, ',');
    if (parts.size() != dim)
      throw InputError(entry, "expected " + std::to_string(dim) + " comma-separated coordinates, found '" +
                                text + "'");
    dealii::Point<dim> p;
    for (unsigned int d = 0; d < dim; ++d)
      {
        std::size_t used = 0;
        try
          {
            p[d] = std::stod(parts[d], &used);
          }
        catch (...)
          {}
        if (used != parts[d].size() || parts[d].empty())
          throw InputError(entry, "'" + parts[d] + "' is not a number");
      }
    return p;
  }

  template dealii::Point<2> parse_point<2>(const std::string &, const std::string &);
  template dealii::Point<3> parse_point<3>(const std::string &, const std::string &);

  template <int dim>
  std::unique_ptr<dealii::FunctionParser<dim>>
  parse_expression(const std::string &entry, const std::string &text, const unsigned int n_components,
                   const std::map<std::string, double> &constants)
  {
    std::map<std::string, double> all_constants = constants;
    all_constants["pi"] = M_PI;
    all_constants["e"]  = M_E;
    std::string constant_names;
    for (const auto &[name, value] : all_constants)
      constant_names += (constant_names.empty() ? "" : ", ") + name;
    const std::vector<std::string> parts = split_list(text, ';');
    if (parts.size() != n_components)
      throw InputError(entry,
                       "expected " + std::to_string(n_components) + " expression" +
                         (n_components > 1 ? "s separated by ';'" : "") + ", found " +
                         std::to_string(parts.size()) + " in '" + text + "'");
    const std::string variables = dim == 2 ? "x,y,t" : "x,y,z,t";
    auto              function  = std::make_unique<dealii::FunctionParser<dim>>(n_components);
    // deal.II prints muparser's complaint to std::cerr: keep it for our message.
    std::ostringstream complaint;
    std::streambuf    *cerr_buffer = std::cerr.rdbuf(complaint.rdbuf());
    try
      {
        function->initialize(variables, parts, all_constants, true);
        // muparser reports unknown variables only on evaluation.
        dealii::Vector<double> value(n_components);
        function->vector_value(dealii::Point<dim>(), value);
      }
    catch (const std::exception &)
      {
        std::cerr.rdbuf(cerr_buffer);
        std::string why   = complaint.str();
        const auto  begin = why.find("Message:");
        why = begin == std::string::npos ? "syntax error" : why.substr(begin + 8, why.find('\n', begin) - begin - 8);
        throw InputError(entry, "cannot evaluate the expression '" + text + "' (variables " +
                                  variables + ", constants " + constant_names + "):" + why);
      }
    std::cerr.rdbuf(cerr_buffer);
    return function;
  }

  template std::unique_ptr<dealii::FunctionParser<2>>
  parse_expression<2>(const std::string &, const std::string &, unsigned int,
                      const std::map<std::string, double> &);
  template std::unique_ptr<dealii::FunctionParser<3>>
  parse_expression<3>(const std::string &, const std::string &, unsigned int,
                      const std::map<std::string, double> &);
} // namespace topofem
