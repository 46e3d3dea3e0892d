#include <topofem/vertex_model/envelope_ldlt.h>

#include <algorithm>

namespace topofem::vertex_model
{
  namespace
  {
    // The graph of the matrix's off-diagonal pattern, compressed rows.
    struct Graph
    {
      std::vector<int> start, neighbour;
      int
      degree(const int u) const
      {
        return start[u + 1] - start[u];
      }
    };

    // Breadth-first search of the component of `root` over unknowns not yet
    // marked with `stamp`, neighbours visited by increasing degree
    // (Cuthill–McKee); appends to `order`, records `level`. Returns the number
    // of levels.
    int
    cuthill_mckee(const Graph &g, const int root, const int stamp, std::vector<int> &mark, std::vector<int> &level,
                  std::vector<int> &order)
    {
      const std::size_t begin = order.size();
      order.push_back(root);
      mark[root]  = stamp;
      level[root] = 0;
      int depth   = 0;
      for (std::size_t head = begin; head < order.size(); ++head)
        {
          const int         u     = order[head];
          const std::size_t added = order.size();
          for (int k = g.start[u]; k < g.start[u + 1]; ++k)
            {
              const int v = g.neighbour[k];
              if (mark[v] == stamp)
                continue;
              mark[v]  = stamp;
              level[v] = level[u] + 1;
              depth    = std::max(depth, level[v]);
              // insertion by degree (the lists are short)
              order.push_back(v);
              for (std::size_t m = order.size() - 1; m > added && g.degree(order[m - 1]) > g.degree(v); --m)
                std::swap(order[m - 1], order[m]);
            }
        }
      return depth + 1;
    }
  } // namespace

  void
  EnvelopeLDLT::analyze(const Matrix &lower)
  {
    n = lower.rows();
    Graph g;
    g.start.assign(n + 1, 0);
    for (int c = 0; c < lower.outerSize(); ++c)
      for (Matrix::InnerIterator it(lower, c); it; ++it)
        if (it.row() != c)
          ++g.start[c + 1], ++g.start[it.row() + 1];
    for (unsigned int u = 0; u < n; ++u)
      g.start[u + 1] += g.start[u];
    g.neighbour.resize(g.start[n]);
    {
      std::vector<int> fill(g.start.begin(), g.start.end() - 1);
      for (int c = 0; c < lower.outerSize(); ++c)
        for (Matrix::InnerIterator it(lower, c); it; ++it)
          if (it.row() != c)
            {
              g.neighbour[fill[c]++]        = it.row();
              g.neighbour[fill[it.row()]++] = c;
            }
    }

    // Reverse Cuthill–McKee from a pseudo-peripheral unknown of each component
    // (George–Liu: restart from the last level's least connected unknown while
    // the number of levels grows). Trial searches mark with their own stamps.
    std::vector<int> order, trial, level(n, 0), mark(n, 0), done(n, 0);
    order.reserve(n);
    trial.reserve(n);
    int stamp = 1;
    for (unsigned int seed = 0; seed < n; ++seed)
      {
        if (done[seed])
          continue;
        int root = seed, depth = 0;
        for (int pass = 0; pass < 8; ++pass)
          {
            trial.clear();
            const int d = cuthill_mckee(g, root, ++stamp, mark, level, trial);
            if (pass > 0 && d <= depth)
              break;
            depth    = d;
            int best = trial.back();
            for (auto it = trial.rbegin(); it != trial.rend() && level[*it] == level[trial.back()]; ++it)
              if (g.degree(*it) < g.degree(best))
                best = *it;
            root = best;
          }
        const std::size_t begin = order.size();
        cuthill_mckee(g, root, ++stamp, mark, level, order);
        for (std::size_t k = begin; k < order.size(); ++k)
          done[order[k]] = 1;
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
