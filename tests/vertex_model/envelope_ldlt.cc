// The envelope LDL^T (envelope_ldlt.h) against exact identities:
// 1. a random symmetric positive definite matrix on the pattern of a grid
//    (5-point neighbours, two unknowns per node) plus a second, disconnected
//    grid: A x = b solved to round-off (residual < 1e-12 |b|), the same x as
//    Eigen's general sparse LDL^T (1e-12), under any numbering of the unknowns;
// 2. the ordering: a shuffled long strip becomes a narrow band;
// 3. an indefinite matrix is refused (factorize returns false).

#include "check.h"

#include <topofem/vertex_model/envelope_ldlt.h>

#include <eigen3/Eigen/SparseCholesky>

#include <algorithm>
#include <numeric>
#include <random>

using namespace vm_test;
using topofem::vertex_model::EnvelopeLDLT;
using Matrix = EnvelopeLDLT::Matrix;

namespace
{
  // Grids of nx x ny nodes (two unknowns each), numbered by `numbering`;
  // off-diagonal values random in [-1, 1], the diagonal larger than the row sum.
  Matrix
  grid_matrix(const std::vector<std::pair<int, int>> &grids, const std::vector<int> &numbering, std::mt19937 &rng)
  {
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Eigen::Triplet<double>>    t;
    int                                    offset = 0;
    for (const auto &[nx, ny] : grids)
      {
        auto node = [&](int i, int j) { return offset + 2 * (i * ny + j); };
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < ny; ++j)
            for (int a = 0; a < 2; ++a)
              {
                const int r = node(i, j) + a;
                t.emplace_back(r, r, 12.0);
                if (a == 1)
                  t.emplace_back(r, r - 1, u(rng));
                if (i + 1 < nx)
                  for (int b = 0; b < 2; ++b)
                    t.emplace_back(node(i + 1, j) + b, r, u(rng));
                if (j + 1 < ny)
                  for (int b = 0; b < 2; ++b)
                    t.emplace_back(node(i, j + 1) + b, r, u(rng));
              }
        offset += 2 * nx * ny;
      }
    for (auto &e : t)
      e = Eigen::Triplet<double>(numbering[e.row()], numbering[e.col()], e.value());
    for (auto &e : t)
      if (e.row() < e.col())
        e = Eigen::Triplet<double>(e.col(), e.row(), e.value());
    Matrix m(offset, offset);
    m.setFromTriplets(t.begin(), t.end());
    m.makeCompressed();
    return m;
  }
} // namespace

int
main()
{
  std::mt19937 rng(7);
  const std::vector<std::pair<int, int>> grids{{9, 13}, {4, 5}};
  const int                              n = 2 * (9 * 13 + 4 * 5);
  std::vector<int>                       identity(n), shuffled(n);
  std::iota(identity.begin(), identity.end(), 0);
  shuffled = identity;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);

  for (const auto *numbering : {&identity, &shuffled})
    {
      const Matrix lower = grid_matrix(grids, *numbering, rng);
      std::cout << (numbering == &identity ? "Grid numbering:\n" : "Shuffled numbering:\n");
      EnvelopeLDLT envelope;
      envelope.analyze(lower);
      check("factorises", envelope.factorize(lower));
      Eigen::VectorXd b(n);
      std::uniform_real_distribution<double> u(-1, 1);
      for (int i = 0; i < n; ++i)
        b[i] = u(rng);
      Eigen::VectorXd x;
      envelope.solve(b, x);
      const Eigen::VectorXd residual = lower.selfadjointView<Eigen::Lower>() * x - b;
      check_close("|A x - b| / |b|", residual.norm() / b.norm(), 0, 1e-12);
      Eigen::SimplicialLDLT<Matrix> reference(lower);
      check_close("|x - x_sparse LDL^T| / |x|", (x - reference.solve(b)).norm() / x.norm(), 0, 1e-12);
      // Refactorising new values on the same pattern.
      Matrix scaled = lower;
      for (int k = 0; k < scaled.nonZeros(); ++k)
        scaled.valuePtr()[k] *= 1 + 0.1 * (k % 3);
      check("refactorises on the same pattern", envelope.factorize(scaled));
      envelope.solve(b, x);
      check_close("|A' x - b| / |b|", (scaled.selfadjointView<Eigen::Lower>() * x - b).norm() / b.norm(), 0, 1e-12);
    }

  std::cout << "Ordering of a shuffled 2 x 200 node strip:\n";
  {
    // Shuffled, its envelope would hold ~n^2/2 entries (~n^3/6 multiply-adds);
    // reordered, the strip is a band of ~2 nodes (4 unknowns) per level, so
    // every row reaches back at most ~3 nodes: < n 8^2 multiply-adds.
    std::vector<int> strip(800);
    std::iota(strip.begin(), strip.end(), 0);
    std::shuffle(strip.begin(), strip.end(), rng);
    const Matrix lower = grid_matrix({{2, 200}}, strip, rng);
    EnvelopeLDLT envelope;
    envelope.analyze(lower);
    check("reverse Cuthill–McKee makes it a band: flops < 800 * 8^2", envelope.flops() < 800 * 64,
          std::to_string(envelope.flops()));
    check("and it factorises", envelope.factorize(lower));
  }

  std::cout << "Indefinite matrix:\n";
  {
    Matrix lower = grid_matrix({{3, 3}}, identity, rng);
    lower.coeffRef(5, 5) = -20;
    EnvelopeLDLT envelope;
    envelope.analyze(lower);
    check("refused", !envelope.factorize(lower));
  }
  return result();
}
