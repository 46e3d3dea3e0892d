#pragma once
// The spontaneous deformation tensor in the surface frame (physics.md §3):
//   lambda = lp p(x)p + ln n*(x)n* + lt t(x)t,  n* = t x p,
// with t the normal of the reference surface, p a unit tangent director, and
// the principal stretches (lp, ln, lt) given by a pattern. New rest lengths
// l0 = | 1/2 (lambda_i + lambda_j) (X_j - X_i) | from the reference positions.
#include <deal.II/base/parameter_handler.h>

#include <topofem/core/registry.h>
#include <topofem/spring_lattice/lattice.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mu
{
  class Parser;
}

namespace topofem::spring_lattice
{
  // Where a node sits on the reference sheet: the variables of the expressions.
  struct NodeCoordinates
  {
    double x, y, z; // reference position of the node's mid-surface point
    double r;       // distance from the symmetry axis
    double theta;   // azimuth about the axis
    double s;       // arc length (geodesic distance from the centre or pole)
    double layer;   // 0 bottom (basal) or thin sheet, 1 top (apical)
  };

  // A muparser expression of x, y, z, r, theta, s, layer and user constants.
  class Expression
  {
  public:
    // Throws InputError(entry, ...) if the expression does not parse.
    Expression(const std::string &text, const std::map<std::string, double> &constants,
               const std::string &entry);
    ~Expression();
    Expression(Expression &&) noexcept;

    double
    operator()(const NodeCoordinates &c) const;

  private:
    std::unique_ptr<mu::Parser>     parser;
    std::unique_ptr<NodeCoordinates> vars; // bound to the parser's variables
  };

  // Parses "a=1, b=2.5" (deal.II's "Function constants" syntax).
  std::map<std::string, double>
  parse_constants(const std::string &text, const std::string &entry);

  class DeformationPattern
  {
  public:
    virtual ~DeformationPattern() = default;

    // Reads its subsection; `prm` is inside "Spring lattice/Spontaneous deformation".
    virtual void
    parse_parameters(dealii::ParameterHandler &prm, const std::map<std::string, double> &constants) = 0;

    // The principal stretches (lp, ln, lt) at a node.
    virtual std::array<double, 3>
    stretches(const NodeCoordinates &c) const = 0;
  };

  using DeformationPatternRegistry = Registry<DeformationPattern>;

  // The frame at each node: director p, n* = t x p, normal t.
  struct Frame
  {
    Vec3 p, n, t;
  };

  enum class Director
  {
    radial,    // away from the symmetry axis, in the tangent plane
    azimuthal, // t x radial
    expression // a user vector field, projected onto the tangent plane
  };

  // The coordinates (x, y, z, r, theta, s, layer) of every node.
  std::vector<NodeCoordinates>
  node_coordinates(const Lattice &lattice);

  // Frames at every node. For `expression`, `field` gives the 3 components.
  std::vector<Frame>
  node_frames(const Lattice &lattice, const std::vector<NodeCoordinates> &coordinates,
              Director director, const std::array<const Expression *, 3> &field);

  // lambda_i at every node.
  std::vector<dealii::Tensor<2, 3>>
  spontaneous_deformation(const std::vector<Frame> &frames, const DeformationPattern &pattern,
                          const std::vector<NodeCoordinates> &coordinates);

  // Sets every spring's rest length to | 1/2 (lambda_i + lambda_j)(X_j - X_i) |.
  void
  set_rest_lengths(Lattice &lattice, const std::vector<dealii::Tensor<2, 3>> &lambda);
} // namespace topofem::spring_lattice

#define TOPOFEM_REGISTER_DEFORMATION_PATTERN(...) \
  TOPOFEM_REGISTER(topofem::spring_lattice::DeformationPatternRegistry, __VA_ARGS__)
