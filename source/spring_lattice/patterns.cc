// Patterns of principal stretches (lp, ln, lt) for the spontaneous deformation.
#include <topofem/core/input_error.h>
#include <topofem/spring_lattice/deformation.h>

#include <cmath>
#include <fstream>
#include <algorithm>
#include <sstream>

namespace topofem::spring_lattice
{
  namespace
  {
    const std::string base = "Spring lattice/Spontaneous deformation/";
    const std::string variables_doc =
      " A muparser expression of the reference coordinates x, y, z, r (distance from the "
      "axis), theta (azimuth), s (arc length from the centre or pole) and layer (0 bottom/basal, "
      "1 top/apical; use e.g. 'layer == 1 ? 1.1 : 1' for apical/basal patterns and conditionals "
      "for regions), and of the 'Function constants'.";

    class PrincipalStretches : public DeformationPattern
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Principal stretches");
        prm.declare_entry("lp", "1", dealii::Patterns::Anything(),
                          "Stretch along the director p." + variables_doc);
        prm.declare_entry("ln", "1", dealii::Patterns::Anything(),
                          "Stretch along n* = t x p (in the surface, across the director)." + variables_doc);
        prm.declare_entry("lt", "1", dealii::Patterns::Anything(),
                          "Stretch along the normal t (through the thickness)." + variables_doc);
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::map<std::string, double> &c) override
      {
        prm.enter_subsection("Principal stretches");
        for (const char *name : {"lp", "ln", "lt"})
          e.emplace_back(prm.get(name), c, base + "Principal stretches/" + name);
        prm.leave_subsection();
      }
      std::array<double, 3>
      stretches(const NodeCoordinates &x) const override
      {
        return {e[0](x), e[1](x), e[2](x)};
      }

    private:
      std::vector<Expression> e;
    };

    // physics.md §3: isotropic swelling s with anisotropic stretch a and
    // spontaneous Poisson factor nu_s: lp = s a, ln = s a^(-nu_s), lt given.
    class Swelling : public DeformationPattern
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Swelling");
        prm.declare_entry("Swelling factor", "1", dealii::Patterns::Anything(),
                          "In-plane isotropic swelling s (lp = s a, ln = s a^-nu_s)." + variables_doc);
        prm.declare_entry("Anisotropy", "1", dealii::Patterns::Anything(),
                          "Anisotropic stretch a along the director." + variables_doc);
        prm.declare_entry("Poisson factor", "0", dealii::Patterns::Anything(),
                          "Spontaneous Poisson factor nu_s: the stretch a along p comes with a^-nu_s "
                          "across it (nu_s = 1: area-preserving elongation)." + variables_doc);
        prm.declare_entry("Thickness stretch", "1", dealii::Patterns::Anything(),
                          "lt, the stretch along the normal." + variables_doc);
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::map<std::string, double> &c) override
      {
        prm.enter_subsection("Swelling");
        for (const char *name : {"Swelling factor", "Anisotropy", "Poisson factor", "Thickness stretch"})
          e.emplace_back(prm.get(name), c, base + "Swelling/" + name);
        prm.leave_subsection();
      }
      std::array<double, 3>
      stretches(const NodeCoordinates &x) const override
      {
        const double s = e[0](x), a = e[1](x), nu = e[2](x);
        return {s * a, s * std::pow(a, -nu), e[3](x)};
      }

    private:
      std::vector<Expression> e;
    };

    // Stretches given at scattered points (x, y) of the reference sheet,
    // interpolated by inverse-distance weighting of the 4 nearest points; the
    // `layer` column (optional) selects the layer a row applies to.
    class DataFile : public DeformationPattern
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Data file");
        prm.declare_entry("File name", "", dealii::Patterns::Anything(),
                          "CSV file with a header line and columns x, y, lp, ln, lt[, layer] "
                          "(layer -1 or absent: both layers). Values at the nodes are "
                          "inverse-distance weighted from the 4 nearest rows of the node's layer. "
                          "$TOPOFEM_SOURCE_DIR is replaced by TopoFEM's source folder.");
        prm.declare_entry("Scale", "1", dealii::Patterns::Double(0.),
                          "Factor applied to the x, y columns to match the lattice's units.");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm, const std::map<std::string, double> &) override
      {
        prm.enter_subsection("Data file");
        std::string  f     = prm.get("File name");
        const double scale = prm.get_double("Scale");
        prm.leave_subsection();
        const std::string entry = base + "Data file/File name";
        const std::string key   = "$TOPOFEM_SOURCE_DIR";
        if (const auto p = f.find(key); p != std::string::npos)
          f.replace(p, key.size(), TOPOFEM_SOURCE_DIR);
        std::ifstream in(f);
        if (!in)
          throw InputError(entry, "cannot open '" + f + "'");
        std::string line;
        std::getline(in, line);
        for (unsigned int number = 2; std::getline(in, line); ++number)
          {
            if (line.empty() || line[0] == '#')
              continue;
            std::replace(line.begin(), line.end(), ',', ' ');
            std::istringstream ss(line);
            Row                r{};
            r.layer = -1;
            if (!(ss >> r.x >> r.y >> r.l[0] >> r.l[1] >> r.l[2]))
              throw InputError(entry, f + ":" + std::to_string(number) +
                                        ": expected x, y, lp, ln, lt[, layer]");
            ss >> r.layer;
            r.x *= scale, r.y *= scale;
            if (!(r.l[0] > 0. && r.l[1] > 0. && r.l[2] > 0.))
              throw InputError(entry, f + ":" + std::to_string(number) + ": stretches must be positive");
            rows.push_back(r);
          }
        if (rows.empty())
          throw InputError(entry, "'" + f + "' has no data rows");
      }
      std::array<double, 3>
      stretches(const NodeCoordinates &c) const override
      {
        // The 4 nearest rows of this layer (linear scan: data files are small).
        std::array<std::pair<double, const Row *>, 4> best;
        best.fill({1e300, nullptr});
        for (const Row &r : rows)
          {
            if (r.layer >= 0 && r.layer != int(c.layer))
              continue;
            const double d2 = (r.x - c.x) * (r.x - c.x) + (r.y - c.y) * (r.y - c.y);
            if (d2 < best[3].first)
              {
                best[3] = {d2, &r};
                for (int k = 3; k > 0 && best[k].first < best[k - 1].first; --k)
                  std::swap(best[k], best[k - 1]);
              }
          }
        std::array<double, 3> l{0., 0., 0.};
        double                w_sum = 0.;
        for (const auto &[d2, r] : best)
          {
            if (!r)
              continue;
            if (d2 < 1e-24)
              return r->l;
            const double w = 1. / d2;
            for (unsigned int k = 0; k < 3; ++k)
              l[k] += w * r->l[k];
            w_sum += w;
          }
        if (w_sum == 0.)
          return {1., 1., 1.};
        for (double &v : l)
          v /= w_sum;
        return l;
      }

    private:
      struct Row
      {
        double                x, y;
        std::array<double, 3> l;
        int                   layer;
      };
      std::vector<Row> rows;
    };
  } // namespace
} // namespace topofem::spring_lattice

namespace sl = topofem::spring_lattice;
TOPOFEM_REGISTER_DEFORMATION_PATTERN(
  "principal stretches", "lp, ln, lt given as expressions.",
  [] { return std::make_unique<sl::PrincipalStretches>(); }, &sl::PrincipalStretches::declare_parameters)
TOPOFEM_REGISTER_DEFORMATION_PATTERN(
  "swelling", "Isotropic swelling s with anisotropic stretch a and Poisson factor nu_s: lp = s a, ln = s a^-nu_s.",
  [] { return std::make_unique<sl::Swelling>(); }, &sl::Swelling::declare_parameters)
TOPOFEM_REGISTER_DEFORMATION_PATTERN(
  "data file", "Stretches read from a CSV file of scattered points (x, y, lp, ln, lt[, layer]).",
  [] { return std::make_unique<sl::DataFile>(); }, &sl::DataFile::declare_parameters)
