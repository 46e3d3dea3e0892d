#include <topofem/vertex_model/envelope_ldlt.h>

#include <algorithm>

namespace topofem::vertex_model
{
  namespace
  {
    // Breadth-first search of the component of `start`, neighbours visited by
    // increasing degree (Cuthill–McKee); appends to `order`, marks `level`.
    // Returns the number of levels.
    int
    cuthill_mckee(const std::vector<std::vector<int>> &adjacency, const int start, std::vector<int> &level,
                  std::vector<int> &order)
    {
      const std::size_t begin = order.size();
      order.push_back(start);
      level[start] = 0;
      int               depth = 0;
      std::vector<int>  next;
      for (std::size_t head = begin; head < order.size(); ++head)
        {
          const int u = order[head];
          next.clear();
          for (const int v : adjacency[u])
            if (level[v] < 0)
              {
                level[v] = level[u] + 1;
                depth    = std::max(depth, level[v]);
                next.push_back(v);
              }
          std::stable_sort(next.begin(), next.end(),
                           [&](const int a, const int b) { return adjacency[a].size() < adjacency[b].size(); });
          order.insert(order.end(), next.begin(), next.end());
        }
      return depth + 1;
    }
  } // namespace

  void
  EnvelopeLDLT::analyze(const Matrix &lower)
  {
    n = lower.rows();
    std::vector<std::vector<int>> adjacency(n);
    for (int c = 0; c < lower.outerSize(); ++c)
      for (Matrix::InnerIterator it(lower, c); it; ++it)
        if (it.row() != c)
          {
            adjacency[c].push_back(it.row());
            adjacency[it.row()].push_back(c);
          }

    // Reverse Cuthill–McKee from a pseudo-peripheral unknown of each component
    // (George–Liu: restart from the last level's least connected unknown while
    // the number of levels grows).
    std::vector<int> order, level(n, -1), scratch_level;
    order.reserve(n);
    std::vector<int> scratch;
    for (unsigned int seed = 0; seed < n; ++seed)
      {
        if (level[seed] >= 0)
          continue;
        int start = seed;
        int depth = 0;
        for (int pass = 0; pass < 8; ++pass)
          {
            scratch.clear();
            scratch_level = level;
            const int d   = cuthill_mckee(adjacency, start, scratch_level, scratch);
            if (pass > 0 && d <= depth)
              break;
            depth = d;
            int best = scratch.back();
            for (auto it = scratch.rbegin(); it != scratch.rend() && scratch_level[*it] == scratch_level[scratch.back()];
                 ++it)
              if (adjacency[*it].size() < adjacency[best].size())
                best = *it;
            start = best;
          }
        const std::size_t begin = order.size();
        cuthill_mckee(adjacency, start, level, order);
        std::reverse(order.begin() + begin, order.end());
      }
    new_index.assign(n, 0);
    for (unsigned int i = 0; i < n; ++i)
      new_index[order[i]] = i;

    first.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      first[i] = i;
    for (int c = 0; c < lower.outerSize(); ++c)
      for (Matrix::InnerIterator it(lower, c); it; ++it)
        {
          const int i = std::max(new_index[it.row()], new_index[c]), j = std::min(new_index[it.row()], new_index[c]);
          first[i] = std::min(first[i], j);
        }
    row_start.assign(n + 1, n);
    for (unsigned int i = 0; i < n; ++i)
      row_start[i + 1] = row_start[i] + (i - first[i]);
    values.assign(row_start[n], 0.0);

    place.resize(lower.nonZeros());
    long k = 0;
    for (int c = 0; c < lower.outerSize(); ++c)
      for (Matrix::InnerIterator it(lower, c); it; ++it, ++k)
        {
          const int i = std::max(new_index[it.row()], new_index[c]), j = std::min(new_index[it.row()], new_index[c]);
          place[k]    = i == j ? i : row_start[i] + (j - first[i]);
        }

    // Row i needs, for each j in [f_i, i), a dot product of length j - max(f_i, f_j).
    factor_flops = 0;
    for (unsigned int i = 0; i < n; ++i)
      for (int j = first[i]; j < static_cast<int>(i); ++j)
        factor_flops += j - std::max(first[i], first[j]) + 2;
    work.resize(n);
  }

  bool
  EnvelopeLDLT::factorize(const Matrix &lower)
  {
    std::fill(values.begin(), values.end(), 0.0);
    const double *a = lower.valuePtr();
    for (std::size_t k = 0; k < place.size(); ++k)
      values[place[k]] += a[k];
    double *D = values.data();
    using Segment = Eigen::Map<const Eigen::VectorXd>;
    for (unsigned int i = 0; i < n; ++i)
      {
        double   *row = values.data() + row_start[i];
        const int fi  = first[i];
        // row[j - fi] becomes u_ij = L_ij D_j = A_ij - sum_{k<j} u_ik L_jk.
        for (int j = fi; j < static_cast<int>(i); ++j)
          {
            const int k0 = std::max(fi, first[j]), length = j - k0;
            if (length > 0)
              row[j - fi] -= Segment(row + (k0 - fi), length).dot(Segment(values.data() + row_start[j] + (k0 - first[j]), length));
          }
        double d = D[i];
        for (int j = fi; j < static_cast<int>(i); ++j)
          {
            const double u = row[j - fi], l = u / D[j];
            d -= u * l;
            row[j - fi] = l;
          }
        if (!(d > 0))
          return false;
        D[i] = d;
      }
    return true;
  }

  void
  EnvelopeLDLT::solve(const Eigen::VectorXd &b, Eigen::VectorXd &x) const
  {
    for (unsigned int m = 0; m < n; ++m)
      work[new_index[m]] = b[m];
    using Segment = Eigen::Map<const Eigen::VectorXd>;
    for (unsigned int i = 0; i < n; ++i)
      {
        const int length = i - first[i];
        if (length > 0)
          work[i] -= Segment(values.data() + row_start[i], length).dot(work.segment(first[i], length));
      }
    for (unsigned int i = 0; i < n; ++i)
      work[i] /= values[i];
    for (int i = static_cast<int>(n) - 1; i >= 0; --i)
      {
        const int length = i - first[i];
        if (length > 0)
          work.segment(first[i], length) -= work[i] * Segment(values.data() + row_start[i], length);
      }
    x.resize(n);
    for (unsigned int m = 0; m < n; ++m)
      x[m] = work[new_index[m]];
  }
} // namespace topofem::vertex_model
