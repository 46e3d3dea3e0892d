// Generated reference surfaces: flat disk, square, annulus, spherical cap and
// sphere, and surfaces read from files. Each becomes a thin or thick lattice.
#include <topofem/core/input_error.h>
#include <topofem/spring_lattice/lattice_source.h>
#include <topofem/core/input_file.h>

#include <cmath>
#include <random>

namespace topofem::spring_lattice
{
  namespace
  {
    using dealii::Patterns::Double;
    const double big = Double::max_double_value;

    // A flat sheet in the plane z = 0 from planar points and triangles.
    SampledSurface
    flat_surface(const std::vector<std::array<double, 2>>        &p,
                 const std::vector<std::array<unsigned int, 3>> &triangles)
    {
      SampledSurface s;
      for (const auto &q : p)
        {
          s.points.push_back(Vec3{{q[0], q[1], 0.}});
          s.normals.push_back(Vec3{{0., 0., 1.}});
          s.arc_length.push_back(std::hypot(q[0], q[1]));
        }
      s.triangles = triangles;
      return s;
    }

    // Drops points that no triangle uses (e.g. inside a hole).
    void
    drop_unused_points(SampledSurface &s)
    {
      std::vector<int> new_index(s.points.size(), -1);
      for (const auto &t : s.triangles)
        for (unsigned int v : t)
          new_index[v] = 0;
      SampledSurface out;
      out.axis = s.axis, out.centre = s.centre;
      for (unsigned int i = 0; i < s.points.size(); ++i)
        if (new_index[i] == 0)
          {
            new_index[i] = out.points.size();
            out.points.push_back(s.points[i]);
            out.normals.push_back(s.normals[i]);
            out.arc_length.push_back(s.arc_length[i]);
          }
      for (auto t : s.triangles)
        out.triangles.push_back({unsigned(new_index[t[0]]), unsigned(new_index[t[1]]),
                                 unsigned(new_index[t[2]])});
      s = std::move(out);
    }

    // A source that samples one surface and thickens it.
    class SurfaceSource : public LatticeSource
    {
    public:
      Lattice
      create(const LatticeOptions &o) const override
      {
        return make_lattice(sample(o), o.layers, o.thickness, o.diagonals, o.stiffness);
      }

      virtual SampledSurface
      sample(const LatticeOptions &o) const = 0;
    };

    class Disk : public SurfaceSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Disk");
        prm.declare_entry("Radius", "1", Double(0., big), "Radius of the flat disk (in the x-y plane, centred at 0).");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Disk");
        radius = prm.get_double("Radius");
        prm.leave_subsection();
        if (!(radius > 0.))
          throw InputError("Spring lattice/Lattice/Disk/Radius", "must be positive");
      }
      SampledSurface
      sample(const LatticeOptions &o) const override
      {
        const double R = radius;
        const auto   p = sample_planar_region([R](double x, double y) { return x * x + y * y < R * R; },
                                            {-R, R, -R, R}, circle_points(R, o.spacing), o.spacing,
                                            o.placement, o.seed);
        return flat_surface(p, delaunay_triangles(p, [](double, double) { return true; }));
      }

    private:
      double radius = 1.;
    };

    class Annulus : public SurfaceSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Annulus");
        prm.declare_entry("Inner radius", "0.3", Double(0., big), "Radius of the hole.");
        prm.declare_entry("Outer radius", "1", Double(0., big), "Outer radius (x-y plane, centred at 0).");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Annulus");
        inner = prm.get_double("Inner radius");
        outer = prm.get_double("Outer radius");
        prm.leave_subsection();
        if (!(inner > 0. && outer > inner))
          throw InputError("Spring lattice/Lattice/Annulus/Outer radius",
                           "need 0 < Inner radius < Outer radius");
      }
      SampledSurface
      sample(const LatticeOptions &o) const override
      {
        const double a = inner, b = outer;
        auto         outline = circle_points(b, o.spacing);
        for (const auto &q : circle_points(a, o.spacing))
          outline.push_back(q);
        const auto in = [a, b](double x, double y) {
          const double r2 = x * x + y * y;
          return r2 < b * b && r2 > a * a;
        };
        const auto p = sample_planar_region(in, {-b, b, -b, b}, outline, o.spacing, o.placement, o.seed);
        SampledSurface s = flat_surface(p, delaunay_triangles(p, in));
        drop_unused_points(s);
        return s;
      }

    private:
      double inner = 0.3, outer = 1.;
    };

    class Rectangle : public SurfaceSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Rectangle");
        prm.declare_entry("Length", "2", Double(0., big), "Extent along x (centred at 0).");
        prm.declare_entry("Width", "2", Double(0., big), "Extent along y (centred at 0); equal to Length for a square.");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Rectangle");
        lx = prm.get_double("Length");
        ly = prm.get_double("Width");
        prm.leave_subsection();
        if (!(lx > 0. && ly > 0.))
          throw InputError("Spring lattice/Lattice/Rectangle/Length", "Length and Width must be positive");
      }
      SampledSurface
      sample(const LatticeOptions &o) const override
      {
        const double a = 0.5 * lx, b = 0.5 * ly, h = o.spacing;
        std::vector<std::array<double, 2>> outline;
        const unsigned int nx = std::max(1., std::round(lx / h)), ny = std::max(1., std::round(ly / h));
        for (unsigned int i = 0; i < nx; ++i)
          {
            outline.push_back({-a + lx * i / nx, -b});
            outline.push_back({a - lx * i / nx, b});
          }
        for (unsigned int j = 0; j < ny; ++j)
          {
            outline.push_back({a, -b + ly * j / ny});
            outline.push_back({-a, b - ly * j / ny});
          }
        const auto in = [a, b](double x, double y) { return std::abs(x) < a && std::abs(y) < b; };
        const auto p  = sample_planar_region(in, {-a, a, -b, b}, outline, h, o.placement, o.seed);
        return flat_surface(p, delaunay_triangles(p, [](double, double) { return true; }));
      }

    private:
      double lx = 2., ly = 2.;
    };

    // The cap {polar angle < opening angle} of a sphere of radius R centred at
    // (0, 0, -R), so that its pole is the origin and its axis +z. Sampled in
    // geodesic polar coordinates (s, phi): the flat sample of the disk of radius
    // R * angle is wrapped onto the sphere, s is the geodesic distance to the pole.
    class SphericalCap : public SurfaceSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Spherical cap");
        prm.declare_entry("Radius", "1", Double(0., big), "Radius of the sphere.");
        prm.declare_entry("Opening angle", "60", Double(0., 180.),
                          "Polar angle of the rim in degrees (90: a hemisphere). The pole is at the "
                          "origin, the sphere's centre at (0, 0, -Radius).");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Spherical cap");
        radius = prm.get_double("Radius");
        angle  = prm.get_double("Opening angle") * M_PI / 180.;
        prm.leave_subsection();
        if (!(radius > 0.) || !(angle > 0.) || angle >= M_PI * (1. - 1e-6))
          throw InputError("Spring lattice/Lattice/Spherical cap/Opening angle",
                           "need a positive radius and 0 < angle < 180 degrees");
      }
      SampledSurface
      sample(const LatticeOptions &o) const override
      {
        const double S = radius * angle;
        const auto   p = sample_planar_region([S](double x, double y) { return x * x + y * y < S * S; },
                                            {-S, S, -S, S}, circle_points(S, o.spacing), o.spacing,
                                            o.placement, o.seed);
        SampledSurface s;
        s.triangles = delaunay_triangles(p, [](double, double) { return true; });
        s.centre    = Vec3{{0., 0., -radius}};
        for (const auto &q : p)
          {
            const double sq = std::hypot(q[0], q[1]), th = sq / radius, phi = std::atan2(q[1], q[0]);
            const Vec3   n{{std::sin(th) * std::cos(phi), std::sin(th) * std::sin(phi), std::cos(th)}};
            s.points.push_back(s.centre + radius * n);
            s.normals.push_back(n);
            s.arc_length.push_back(sq);
          }
        return s;
      }

    private:
      double radius = 1., angle = M_PI / 3.;
    };

    class Sphere : public SurfaceSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("Sphere");
        prm.declare_entry("Radius", "1", Double(0., big), "Radius of the sphere (centred at 0).");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("Sphere");
        radius = prm.get_double("Radius");
        prm.leave_subsection();
        if (!(radius > 0.))
          throw InputError("Spring lattice/Lattice/Sphere/Radius", "must be positive");
      }
      SampledSurface
      sample(const LatticeOptions &o) const override
      {
        // "triangular": a Fibonacci spiral with the density of a triangular
        // lattice of the spacing; "poisson disk": seeded dart throwing.
        const double       R = radius, h = o.spacing;
        const unsigned int n = std::max(12., std::round(4. * M_PI * R * R / (std::sqrt(3.) / 2. * h * h)));
        std::vector<Vec3>  dirs;
        if (o.placement == "triangular")
          {
            const double golden = M_PI * (3. - std::sqrt(5.));
            for (unsigned int k = 0; k < n; ++k)
              {
                const double z = 1. - (2. * k + 1.) / n, rho = std::sqrt(1. - z * z);
                dirs.push_back(Vec3{{rho * std::cos(golden * k), rho * std::sin(golden * k), z}});
              }
          }
        else
          {
            std::mt19937                     rng(o.seed);
            std::normal_distribution<double> g(0., 1.);
            const double                     d_min = h / R; // chord on the unit sphere
            for (unsigned int failures = 0; failures < 20 * n && dirs.size() < 2 * n;)
              {
                Vec3 d{{g(rng), g(rng), g(rng)}};
                d /= d.norm();
                bool ok = true;
                for (const auto &e : dirs)
                  if ((d - e).norm_square() < d_min * d_min)
                    {
                      ok = false;
                      break;
                    }
                if (ok)
                  dirs.push_back(d), failures = 0;
                else
                  ++failures;
              }
          }
        SampledSurface s;
        for (const auto &d : dirs)
          {
            s.points.push_back(R * d);
            s.normals.push_back(d);
            s.arc_length.push_back(R * std::acos(std::max(-1., std::min(1., d[2]))));
          }
        s.triangles = convex_hull_triangles(s.points);
        return s;
      }

    private:
      double radius = 1.;
    };

    class SurfaceFile : public SurfaceSource
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.enter_subsection("File");
        prm.declare_entry("File name", "", dealii::Patterns::Anything(),
                          "Triangulated surface (.off, .stl, .obj, .ply read by CGAL; gmsh ASCII .msh, formats 2.2 and 4.1). Its "
                          "vertices are the nodes and its edges the in-plane springs; the node "
                          "spacing is ignored. $TOPOFEM_SOURCE_DIR is replaced by TopoFEM's source "
                          "folder. The arc length s is the distance from the origin.");
        prm.declare_entry("Scale", "1", Double(0., big), "Factor applied to the coordinates.");
        prm.leave_subsection();
      }
      void
      parse_parameters(dealii::ParameterHandler &prm) override
      {
        prm.enter_subsection("File");
        std::string f = prm.get("File name");
        scale         = prm.get_double("Scale");
        prm.leave_subsection();
        const std::string key = "$TOPOFEM_SOURCE_DIR";
        if (const auto p = f.find(key); p != std::string::npos)
          f.replace(p, key.size(), TOPOFEM_SOURCE_DIR);
        file = f;
        if (!is_file(file))
          throw InputError("Spring lattice/Lattice/File/File name",
                           "the surface file '" + file.string() + "' does not exist");
        try
          {
            surface = read_surface_file(file, scale);
          }
        catch (const std::exception &e)
          {
            throw InputError("Spring lattice/Lattice/File/File name", e.what());
          }
      }
      SampledSurface
      sample(const LatticeOptions &) const override
      {
        return surface;
      }

    private:
      std::filesystem::path file;
      double                scale = 1.;
      SampledSurface        surface;
    };
  } // namespace
} // namespace topofem::spring_lattice

namespace sl = topofem::spring_lattice;
TOPOFEM_REGISTER_LATTICE_SOURCE("disk", "A flat disk in the x-y plane.",
                                [] { return std::make_unique<sl::Disk>(); }, &sl::Disk::declare_parameters)
TOPOFEM_REGISTER_LATTICE_SOURCE("annulus", "A flat annulus in the x-y plane.",
                                [] { return std::make_unique<sl::Annulus>(); }, &sl::Annulus::declare_parameters)
TOPOFEM_REGISTER_LATTICE_SOURCE("rectangle", "A flat rectangle (or square) in the x-y plane.",
                                [] { return std::make_unique<sl::Rectangle>(); }, &sl::Rectangle::declare_parameters)
TOPOFEM_REGISTER_LATTICE_SOURCE("spherical cap", "A cap of a sphere, pole at the origin, axis +z.",
                                [] { return std::make_unique<sl::SphericalCap>(); }, &sl::SphericalCap::declare_parameters)
TOPOFEM_REGISTER_LATTICE_SOURCE("sphere", "A closed sphere (connectivity: its convex hull).",
                                [] { return std::make_unique<sl::Sphere>(); }, &sl::Sphere::declare_parameters)
TOPOFEM_REGISTER_LATTICE_SOURCE("file", "A triangulated surface read from a file (OFF/STL/OBJ/PLY/MSH).",
                                [] { return std::make_unique<sl::SurfaceFile>(); }, &sl::SurfaceFile::declare_parameters)
