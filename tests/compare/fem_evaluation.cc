// Point evaluation of TopoFEM field output (FemSnapshot) is exact for fields of
// the output degree: deal.II Q2 (vector) and Q1 (scalar) fields of polynomials
// they contain exactly, written as deal.II writes TopoFEM frames (VTU pieces +
// PVTU, 2 subdivisions, single precision), evaluated at 2000 random points
// (not nodes) on every process, agree with the polynomials to single
// precision (a piecewise-bilinear interpolation of the same nodes would be off
// by about h^2/8 |q''| = 1e-2 here). On 2 processes the frame has 2 pieces.
// A randomly distorted mesh agrees with deal.II's own
// VectorTools::point_value. Periodic wrap: x + L and x are the same location;
// points outside a non-periodic mesh are reported as outside. A .pvd picks the
// frame at the requested time; a frame written with higher-order VTK cells
// is rejected with a message. DistributedFemEvaluation, with each process
// holding only its pieces, gives the same exact values on every process (on 3
// processes also 2 of them reading the 3 pieces).

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <topofem/compare/distributed_evaluation.h>
#include <topofem/compare/fem_snapshot.h>

#include "check.h"

#include <fstream>
#include <random>

using namespace dealii;
using namespace topofem::compare;
using namespace compare_test;
namespace fs = std::filesystem;

namespace
{
  const double Lx = 10, Ly = 6;

  // In Q2 (total degree 2, and a biquadratic term) and in Q1 (bilinear).
  double
  q_a(const Point<2> &p)
  {
    return p[0] * p[0] - 3 * p[0] * p[1] + 0.5 * p[1] * p[1] + p[1] - 2;
  }
  double
  q_b(const Point<2> &p)
  {
    return p[0] * p[0] * p[1] * p[1] / 100 - p[0];
  }
  double
  q_c(const Point<2> &p)
  {
    return 1 + p[0] - 2 * p[1] + p[0] * p[1] / 10;
  }

  class Fields : public Function<2>
  {
  public:
    Fields(double scale)
      : Function<2>(3)
      , scale(scale)
    {}
    double
    value(const Point<2> &p, unsigned int c) const override
    {
      return scale * (c == 0 ? q_a(p) : c == 1 ? q_b(p) : q_c(p));
    }
    double scale;
  };

  // Writes `tria`'s Q2 vector field (q_a, q_b) and Q1 scalar q_c as TopoFEM does
  // (DataOut, 2 subdivisions, VTU pieces + PVTU record). Returns the record.
  template <typename Tria>
  std::string
  write_frame(const Tria &tria, const fs::path &dir, unsigned int frame, double scale, double time, MPI_Comm comm,
              bool higher_order_cells = false, Vector<double> *solution_out = nullptr,
              DoFHandler<2> *dof_out = nullptr)
  {
    const FESystem<2> fe(FE_Q<2>(2), 2, FE_Q<2>(1), 1);
    DoFHandler<2>     dof(tria);
    dof.distribute_dofs(fe);
    Vector<double> solution(dof.n_dofs());
    VectorTools::interpolate(dof, Fields(scale), solution);

    DataOut<2> data_out;
    data_out.attach_dof_handler(dof);
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      2, DataComponentInterpretation::component_is_part_of_vector);
    kinds.push_back(DataComponentInterpretation::component_is_scalar);
    data_out.add_data_vector(solution, std::vector<std::string>{"q", "q", "r"}, DataOut<2>::type_dof_data, kinds);
    data_out.build_patches(2);
    DataOutBase::VtkFlags flags;
    flags.time                     = time;
    flags.write_higher_order_cells = higher_order_cells;
    data_out.set_flags(flags);
    const std::string record = data_out.write_vtu_with_pvtu_record(dir.string() + "/", "solution", frame, comm, 5, 0);
    if (solution_out)
      {
        *solution_out = solution;
        dof_out->reinit(tria);
        dof_out->distribute_dofs(fe);
      }
    return record;
  }

  std::vector<Point<2>>
  random_points(unsigned int n, double margin_outside = 0)
  {
    std::mt19937                     random(7);
    std::uniform_real_distribution<> x(-margin_outside, Lx + margin_outside), y(-margin_outside, Ly + margin_outside);
    std::vector<Point<2>>            points(n);
    for (auto &p : points)
      p = Point<2>(x(random), y(random));
    return points;
  }

  void
  exact_on_affine_mesh(MPI_Comm comm, const fs::path &dir)
  {
    parallel::distributed::Triangulation<2> tria(comm);
    GridGenerator::subdivided_hyper_rectangle(tria, {8, 5}, Point<2>(), Point<2>(Lx, Ly));
    const std::string first  = write_frame(tria, dir, 0, 1.0, 0.0, comm);
    const std::string second = write_frame(tria, dir, 1, 2.0, 0.5, comm);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream pvd(dir / "solution.pvd");
        DataOutBase::write_pvd_record(pvd, {{0.0, first}, {0.5, second}});
      }
    MPI_Barrier(comm);

    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    FemSnapshot<2>     fem(dir / first);
    check(fem.n_patches() == 40 && fem.degree() == 2 && fem.time() == 0.0,
          "frame of " + std::to_string(n_ranks) + " piece(s): 40 patches of degree 2 at t = 0");
    double error_a = 0, error_b = 0, error_c = 0, scale = 0;
    for (const auto &p : random_points(2000))
      {
        const auto where = fem.locate(p);
        if (!where)
          {
            error_a = 1e300;
            continue;
          }
        const auto q = fem.value(*where, "q"), r = fem.value(*where, "r");
        error_a      = std::max(error_a, std::abs(q[0] - q_a(p)));
        error_b      = std::max(error_b, std::abs(q[1] - q_b(p)));
        error_c      = std::max(error_c, std::abs(r[0] - q_c(p)));
        scale        = std::max({scale, std::abs(q_a(p)), std::abs(q_b(p)), std::abs(q_c(p))});
      }
    // Single precision: the nodes and values carry a relative error of 6e-8.
    const double tolerance = 2e-6 * scale;
    check(error_a < tolerance && error_b < tolerance && error_c < tolerance,
          "2000 random points: max errors " + std::to_string(error_a) + " (Q2, total degree 2), " +
            std::to_string(error_b) + " (Q2, biquadratic), " + std::to_string(error_c) + " (Q1) < " +
            std::to_string(tolerance) + " = 2e-6 max|q|");

    // Periodic wrap along both axes.
    FemSnapshot<2> periodic(dir / first);
    periodic.set_periodic({true, true});
    bool same = true;
    for (const auto &p : random_points(200))
      {
        const auto a = periodic.locate(p), b = periodic.locate(p + Point<2>(Lx, 0)),
                   c = periodic.locate(p + Point<2>(-2 * Lx, 3 * Ly));
        same = same && a && b && c && a->patch == b->patch && a->patch == c->patch &&
               a->reference.distance(b->reference) < 1e-9 && a->reference.distance(c->reference) < 1e-9;
      }
    const auto corner = periodic.locate(Point<2>(Lx, Ly)), origin = periodic.locate(Point<2>(0, 0));
    same              = same && corner && origin &&
           std::abs(periodic.value(*corner, "q")[0] - periodic.value(*origin, "q")[0]) < 1e-12;
    check(same, "periodic: x, x + (L, 0) and x + (-2L, 3H) evaluate at the same place; (L, H) wraps to (0, 0)");
    check(!fem.locate(Point<2>(-0.01, 3)) && !fem.locate(Point<2>(Lx + 0.01, 3)) && fem.locate(Point<2>(Lx, Ly)),
          "not periodic: points just outside are outside, the corner (L, H) inside");

    // A time series picks the frame at the requested time.
    FemSnapshot<2> late(dir / "solution.pvd", 0.5, 1e-9);
    const auto     where = late.locate(Point<2>(3.3, 2.2));
    check(late.time() == 0.5 && where && std::abs(late.value(*where, "q")[0] - 2 * q_a(Point<2>(3.3, 2.2))) < 1e-4,
          "solution.pvd at t = 0.5: the second frame (values doubled)");
    check_throws([&] { FemSnapshot<2>(dir / "solution.pvd", 0.3, 1e-6); }, {"solution.pvd", "no frame at t = 0.3", "0.5"},
                 "solution.pvd at t = 0.3: no such frame, the frames listed");
    check_throws([&] { FemSnapshot<2>(dir / first).field("pressure"); }, {"no field 'pressure'", "q, r"},
                 "a missing field is named with the fields the file has");
  }

  // The same frames, evaluated by DistributedFemEvaluation: each process holds
  // only its pieces (or, for a single-piece frame, its share of the patches),
  // and every process gets the exact values at every point, across the
  // periodic boundaries too.
  void
  distributed_evaluation(MPI_Comm comm, const fs::path &dir)
  {
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    parallel::distributed::Triangulation<2> tria(comm);
    GridGenerator::subdivided_hyper_rectangle(tria, {8, 5}, Point<2>(), Point<2>(Lx, Ly));
    const std::string pieces = write_frame(tria, dir, 7, 1.0, 0.25, comm);
    std::string       single;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        Triangulation<2> serial;
        GridGenerator::subdivided_hyper_rectangle(serial, {8, 5}, Point<2>(), Point<2>(Lx, Ly));
        fs::create_directories(dir / "single");
        single = "single/" + write_frame(serial, dir / "single", 0, 1.0, 0.25, MPI_COMM_SELF);
      }
    single = Utilities::MPI::broadcast(comm, single, 0);

    const std::vector<Point<2>> inside = random_points(2000);
    std::vector<Point<2>>       beyond; // inside + (L, 0), (-2L, 3H), and just across the corners
    for (std::size_t i = 0; i < inside.size(); ++i)
      beyond.push_back(inside[i] + (i % 2 ? Point<2>(Lx, 0) : Point<2>(-2 * Lx, 3 * Ly)));
    std::vector<Point<2>> outside = {Point<2>(-0.01, 3), Point<2>(Lx + 0.01, 3), Point<2>(5, Ly + 1e-3)};

    // On 3 processes, also 2 of them reading the 3 pieces (one reads two).
    MPI_Comm           pair     = MPI_COMM_NULL;
    const unsigned int rank     = Utilities::MPI::this_mpi_process(comm);
    if (n_ranks == 3)
      MPI_Comm_split(comm, rank < 2 ? 0 : MPI_UNDEFINED, rank, &pair);
    std::vector<std::pair<std::string, MPI_Comm>> cases = {{pieces, comm}, {single, comm}};
    if (pair != MPI_COMM_NULL)
      cases.emplace_back(pieces, pair);

    for (const auto &[frame, readers] : cases)
      {
        const unsigned int                n_readers = Utilities::MPI::n_mpi_processes(readers);
        const DistributedFemEvaluation<2> fem(readers, dir / frame);
        const DistributedFemEvaluation<2> periodic(readers, dir / frame, std::nullopt, 1e-6, {true, true});
        const std::size_t held = fem.local().n_patches(), total = Utilities::MPI::sum(held, readers);
        check(fem.n_patches() == 40 && total == 40 && (n_readers == 1 || Utilities::MPI::max(held, readers) < 40) &&
                fem.degree() == 2 && fem.time() == 0.25 && fem.n_components("q") == 3 && fem.n_components("r") == 1,
              frame + ": 40 patches of degree 2 at t = 0.25, " + std::to_string(held) + " held here");

        const auto   a = fem.evaluate(inside, {"q", "r"}), b = periodic.evaluate(beyond, {"q", "r"});
        const auto   c = fem.evaluate(outside, {"q"});
        double       error = 0, scale = 0;
        unsigned int found = 0;
        for (std::size_t i = 0; i < inside.size(); ++i)
          {
            const Point<2> &p = inside[i];
            found += a.found[i] + b.found[i];
            for (const auto *v : {&a, &b})
              error = std::max({error, std::abs(v->values.at("q")[3 * i] - q_a(p)),
                                std::abs(v->values.at("q")[3 * i + 1] - q_b(p)),
                                std::abs(v->values.at("r")[i] - q_c(p))});
            scale = std::max({scale, std::abs(q_a(p)), std::abs(q_b(p)), std::abs(q_c(p))});
          }
        check(found == 2 * inside.size() && error < 2e-6 * scale,
              frame + " on " + std::to_string(n_readers) + " process(es): 2000 points and their periodic images, max error " +
                std::to_string(error) + " < 2e-6 max|q| = " + std::to_string(2e-6 * scale));
        check(!c.found[0] && !c.found[1] && !c.found[2] && c.values.at("q")[0] == 0,
              frame + ": points just outside a non-periodic mesh are outside on every process");
        check_throws([&] { fem.n_components("pressure"); }, {"no field 'pressure'", "q, r"},
                     frame + ": a missing field is named with the fields the frame has");
      }
    check_throws([&] { DistributedFemEvaluation<2>(comm, dir / "missing.pvtu"); }, {"missing.pvtu", "cannot open"},
                 "a missing frame: the same message on every process");
    if (pair != MPI_COMM_NULL)
      MPI_Comm_free(&pair);
  }

  void
  distorted_mesh_against_deal_ii(const fs::path &dir)
  {
    Triangulation<2> tria;
    GridGenerator::subdivided_hyper_rectangle(tria, {8, 5}, Point<2>(), Point<2>(Lx, Ly));
    GridTools::distort_random(0.25, tria, true, 3);
    Vector<double> solution;
    DoFHandler<2>  dof;
    const std::string record = write_frame(tria, dir, 0, 1.0, 0.0, MPI_COMM_SELF, false, &solution, &dof);
    FemSnapshot<2>    fem(dir / record);
    double            error = 0, scale = 0;
    unsigned int      found = 0;
    Vector<double>    exact(3);
    for (const auto &p : random_points(1000))
      {
        const auto where = fem.locate(p);
        if (!where)
          continue; // the distorted boundary moved: no longer in the mesh
        ++found;
        VectorTools::point_value(dof, solution, p, exact);
        const auto q = fem.value(*where, "q"), r = fem.value(*where, "r");
        error        = std::max({error, std::abs(q[0] - exact[0]), std::abs(q[1] - exact[1]), std::abs(r[0] - exact[2])});
        scale        = std::max({scale, std::abs(exact[0]), std::abs(exact[1]), std::abs(exact[2])});
      }
    check(found > 950 && error < 2e-6 * scale,
          "distorted mesh: " + std::to_string(found) + " points, max difference to VectorTools::point_value " +
            std::to_string(error) + " < 2e-6 max|q| = " + std::to_string(2e-6 * scale));

    const std::string higher = write_frame(tria, dir, 1, 1.0, 0.0, MPI_COMM_SELF, true);
    check_throws([&] { FemSnapshot<2>{dir / higher}; }, {"not deal.II patches"},
                 "a frame with higher-order VTK cells is rejected");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const unsigned int               rank = Utilities::MPI::this_mpi_process(comm);
  const fs::path dir = fs::temp_directory_path() / ("topofem_compare_fem_" + std::to_string(Utilities::MPI::n_mpi_processes(comm)));
  const fs::path own = dir / ("rank" + std::to_string(rank));
  if (rank == 0)
    fs::create_directories(dir);
  MPI_Barrier(comm);
  fs::create_directories(own);

  exact_on_affine_mesh(comm, dir);
  distributed_evaluation(comm, dir);
  distorted_mesh_against_deal_ii(own);

  const int all = Utilities::MPI::sum(failures, comm);
  MPI_Barrier(comm);
  if (rank == 0)
    {
      fs::remove_all(dir);
      std::cout << (all == 0 ? "all passed" : std::to_string(all) + " failed") << std::endl;
    }
  return all == 0 ? 0 : 1;
}
