#include <topofem/core/input_error.h>
#include <topofem/spring_lattice/deformation.h>

#include <muParser.h>

#include <cmath>
#include <sstream>

namespace topofem::spring_lattice
{
  Expression::Expression(const std::string &text, const std::map<std::string, double> &constants,
                         const std::string &entry)
    : parser(std::make_unique<mu::Parser>())
    , vars(std::make_unique<NodeCoordinates>(NodeCoordinates{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.}))
  {
    try
      {
        parser->DefineVar("x", &vars->x);
        parser->DefineVar("y", &vars->y);
        parser->DefineVar("z", &vars->z);
        parser->DefineVar("r", &vars->r);
        parser->DefineVar("theta", &vars->theta);
        parser->DefineVar("s", &vars->s);
        parser->DefineVar("layer", &vars->layer);
        parser->DefineConst("pi", M_PI);
        for (const auto &[name, value] : constants)
          parser->DefineConst(name, value);
        parser->SetExpr(text);
        parser->Eval(); // reports unknown names and syntax errors now
      }
    catch (const mu::Parser::exception_type &e)
      {
        throw InputError(entry, "cannot evaluate '" + text + "': " + e.GetMsg() +
                                  " (variables: x, y, z, r, theta, s, layer, pi and the constants)");
      }
  }

  Expression::~Expression() = default;
  Expression::Expression(Expression &&) noexcept = default;

  double
  Expression::operator()(const NodeCoordinates &c) const
  {
    *vars = c;
    return parser->Eval();
  }

  std::map<std::string, double>
  parse_constants(const std::string &text, const std::string &entry)
  {
    std::map<std::string, double> c;
    std::stringstream             ss(text);
    for (std::string item; std::getline(ss, item, ',');)
      {
        if (item.find_first_not_of(" \t") == std::string::npos)
          continue;
        const auto eq = item.find('=');
        const auto trim = [](std::string s) {
          s.erase(0, s.find_first_not_of(" \t"));
          s.erase(s.find_last_not_of(" \t") + 1);
          return s;
        };
        if (eq == std::string::npos)
          throw InputError(entry, "expected 'name = value' in '" + item + "'");
        const std::string name = trim(item.substr(0, eq)), value = trim(item.substr(eq + 1));
        try
          {
            std::size_t used = 0;
            c[name]          = std::stod(value, &used);
            if (used != value.size())
              throw std::invalid_argument(value);
          }
        catch (const std::exception &)
          {
            throw InputError(entry, "'" + value + "' is not a number (constant '" + name + "')");
          }
      }
    return c;
  }

  std::vector<NodeCoordinates>
  node_coordinates(const Lattice &lattice)
  {
    // An orthonormal pair (e1, e2) perpendicular to the axis for the azimuth.
    const Vec3 a  = lattice.axis / lattice.axis.norm();
    Vec3       e1 = std::abs(a[0]) < 0.9 ? Vec3{{1., 0., 0.}} : Vec3{{0., 1., 0.}};
    e1 -= (e1 * a) * a;
    e1 /= e1.norm();
    const Vec3 e2 = dealii::cross_product_3d(a, e1);

    std::vector<NodeCoordinates> c(lattice.n_nodes());
    for (unsigned int i = 0; i < lattice.n_nodes(); ++i)
      {
        // The mid-surface point on the node's normal.
        const double offset =
          lattice.n_layers == 2 ? (lattice.layer[i] == 0 ? -0.5 : 0.5) * lattice.thickness : 0.;
        const Vec3 x = lattice.reference[i] - offset * lattice.normal[i];
        const Vec3 d = x - lattice.centre;
        const Vec3 radial = d - (d * a) * a;
        c[i] = {x[0], x[1], x[2], radial.norm(), std::atan2(radial * e2, radial * e1),
                lattice.arc_length[i], double(lattice.layer[i])};
      }
    return c;
  }

  std::vector<Frame>
  node_frames(const Lattice &lattice, const std::vector<NodeCoordinates> &coordinates,
              const Director director, const std::array<const Expression *, 3> &field)
  {
    const Vec3         a = lattice.axis / lattice.axis.norm();
    std::vector<Frame> frames(lattice.n_nodes());
    for (unsigned int i = 0; i < lattice.n_nodes(); ++i)
      {
        const Vec3 t = lattice.normal[i];
        const Vec3 x{{coordinates[i].x, coordinates[i].y, coordinates[i].z}};
        Vec3       q;
        if (director == Director::expression)
          for (unsigned int d = 0; d < 3; ++d)
            q[d] = (*field[d])(coordinates[i]);
        else
          {
            const Vec3 dx = x - lattice.centre;
            q             = dx - (dx * a) * a;
          }
        q -= (q * t) * t; // into the tangent plane
        if (q.norm() < 1e-12 * (1. + x.norm()))
          {
            // On the axis (or a vanishing field) any tangent direction will do:
            // the pattern is isotropic there for any smooth director.
            q = std::abs(t[0]) < 0.9 ? Vec3{{1., 0., 0.}} : Vec3{{0., 1., 0.}};
            q -= (q * t) * t;
          }
        q /= q.norm();
        if (director == Director::azimuthal)
          q = dealii::cross_product_3d(t, q);
        frames[i] = {q, dealii::cross_product_3d(t, q), t};
      }
    return frames;
  }

  std::vector<dealii::Tensor<2, 3>>
  spontaneous_deformation(const std::vector<Frame> &frames, const DeformationPattern &pattern,
                          const std::vector<NodeCoordinates> &coordinates)
  {
    std::vector<dealii::Tensor<2, 3>> lambda(frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i)
      {
        const auto  l = pattern.stretches(coordinates[i]);
        const auto &f = frames[i];
        lambda[i]     = l[0] * dealii::outer_product(f.p, f.p) + l[1] * dealii::outer_product(f.n, f.n) +
                    l[2] * dealii::outer_product(f.t, f.t);
      }
    return lambda;
  }

  void
  set_rest_lengths(Lattice &lattice, const std::vector<dealii::Tensor<2, 3>> &lambda)
  {
    for (Spring &s : lattice.springs)
      s.rest_length = (0.5 * (lambda[s.i] + lambda[s.j]) *
                       (lattice.reference[s.j] - lattice.reference[s.i]))
                        .norm();
  }
} // namespace topofem::spring_lattice
