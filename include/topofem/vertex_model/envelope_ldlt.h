#pragma once
// LDL^T factorisation of a sparse symmetric positive definite matrix in
// envelope (skyline) storage, after a reverse Cuthill–McKee ordering. Row i
// of L is kept densely from its first nonzero column f_i to the diagonal, so
// the factorisation is a sequence of contiguous dot products (vectorised)
// and needs no symbolic elimination: its set-up is one breadth-first search.
// For the vertex model's small systems (Rosenbrock, integrators.h: 2 unknowns
// per junction, a few hundred junctions) this is about twice as fast as a
// general sparse LDL^T and its analysis together; the envelope grows like
// n^(3/2) on a surface mesh, so `flops()` tells the caller when to use a
// general sparse factorisation instead.

#include <eigen3/Eigen/SparseCore>

#include <vector>

namespace topofem::vertex_model
{
  class EnvelopeLDLT
  {
  public:
    using Matrix = Eigen::SparseMatrix<double>; // column-major, compressed

    // Orders the unknowns of `lower` (the lower triangle, diagonal included,
    // of a symmetric matrix) and lays out the envelope of the reordered L.
    void
    analyze(const Matrix &lower);

    // Multiply–adds of a factorisation with this envelope.
    double
    flops() const
    {
      return factor_flops;
    }

    // Factorises `lower` (the pattern given to analyze()). Returns false if a
    // pivot is not positive (the matrix is not positive definite).
    bool
    factorize(const Matrix &lower);

    // x = A^{-1} b.
    void
    solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) const;

  private:
    unsigned int           n = 0;
    std::vector<int>       new_index;   // new_index[old] (the ordering)
    std::vector<int>       first;       // first column of row i of L (new indices)
    std::vector<long>      row_start;   // row i's envelope in `values`, after the n pivots
    std::vector<long>      place;       // where entry k of `lower` goes in `values`
    std::vector<double>    values;      // D (n) then the rows of L
    mutable Eigen::VectorXd work;
    double                 factor_flops = 0;
  };
} // namespace topofem::vertex_model
