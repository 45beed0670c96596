#include "trials/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace evonav::trials {

double quantile(std::vector<double> v, double p) {
  if (v.empty()) throw std::invalid_argument("quantile of an empty sample");
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

BoxStats box_stats(const std::vector<double>& v) {
  BoxStats b;
  b.n = static_cast<int>(v.size());
  b.q1 = quantile(v, 0.25);
  b.median = quantile(v, 0.5);
  b.q3 = quantile(v, 0.75);
  b.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  const double iqr = b.q3 - b.q1, lo = b.q1 - 1.5 * iqr, hi = b.q3 + 1.5 * iqr;
  b.whisker_lo = b.q1;
  b.whisker_hi = b.q3;
  for (double x : v) {
    if (x < lo || x > hi) {
      b.outliers.push_back(x);
      continue;
    }
    b.whisker_lo = std::min(b.whisker_lo, x);
    b.whisker_hi = std::max(b.whisker_hi, x);
  }
  std::sort(b.outliers.begin(), b.outliers.end());
  return b;
}

namespace {

// Number of ways to pick m of the values 1..N (N = m + n) with rank sum s, for s = 0 .. max; counts[s] of the
// U statistic (rank sum minus m (m + 1) / 2) by the standard recursion over (m, n).
std::vector<double> u_distribution(int m, int n) {
  // f[i][j][u]: counts for samples of sizes i and j. Built iteratively: f(i, j, u) = f(i-1, j, u-j) + f(i, j-1, u).
  std::vector<std::vector<std::vector<double>>> f(m + 1, std::vector<std::vector<double>>(n + 1));
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) {
      f[i][j].assign(static_cast<std::size_t>(i) * j + 1, 0.0);
      if (i == 0 || j == 0) {
        f[i][j][0] = 1.0;
        continue;
      }
      for (int u = 0; u <= i * j; ++u) {
        double c = 0.0;
        if (u - j >= 0 && u - j <= (i - 1) * j) c += f[i - 1][j][u - j];
        if (u <= i * (j - 1)) c += f[i][j - 1][u];
        f[i][j][u] = c;
      }
    }
  }
  return f[m][n];
}

// With ties: the number of ways to pick m of the doubled mid-ranks `r2` (whole numbers) with each doubled sum s.
std::vector<double> tied_sum_distribution(const std::vector<long>& r2, int m) {
  long total = 0;
  for (long r : r2) total += r;
  std::vector<std::vector<double>> f(m + 1, std::vector<double>(static_cast<std::size_t>(total) + 1, 0.0));
  f[0][0] = 1.0;
  for (long r : r2) {  // each value in turn: in the sample or not
    for (int k = m; k >= 1; --k) {
      for (long s = total; s >= r; --s) f[k][s] += f[k - 1][s - r];
    }
  }
  return f[m];
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

RankSum wilcoxon_rank_sum(const std::vector<double>& x, const std::vector<double>& y, int exact_limit) {
  const int nx = static_cast<int>(x.size()), ny = static_cast<int>(y.size());
  if (nx == 0 || ny == 0) throw std::invalid_argument("rank-sum test needs two non-empty samples");
  std::vector<std::pair<double, int>> all;
  for (double v : x) all.push_back({v, 0});
  for (double v : y) all.push_back({v, 1});
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const int n = nx + ny;
  std::vector<double> rank(n);
  double tie_term = 0.0;  // sum over tie groups of t^3 - t
  bool ties = false;
  for (int i = 0; i < n;) {
    int j = i;
    while (j + 1 < n && all[j + 1].first == all[i].first) ++j;
    const double r = (i + j + 2) / 2.0;  // average of ranks i+1 .. j+1
    for (int k = i; k <= j; ++k) rank[k] = r;
    const double t = j - i + 1;
    tie_term += t * t * t - t;
    ties = ties || t > 1;
    i = j + 1;
  }
  double rx = 0.0;
  for (int k = 0; k < n; ++k) {
    if (all[k].second == 0) rx += rank[k];
  }
  RankSum res;
  res.w = rx - nx * (nx + 1) / 2.0;
  if (ties && nx <= exact_limit && ny <= exact_limit) {
    // The permutation distribution of x's rank sum over every way to pick nx of the n mid-ranks (doubled, so whole).
    std::vector<long> r2(n);
    for (int k = 0; k < n; ++k) r2[k] = std::lround(2 * rank[k]);
    const auto counts = tied_sum_distribution(r2, nx);
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    const long obs = std::lround(2 * rx);
    double le = 0.0, ge = 0.0;
    for (long s = 0; s < static_cast<long>(counts.size()); ++s) (s <= obs ? le : ge) += counts[s];
    ge += counts[obs];
    res.p = std::min(1.0, 2.0 * std::min(le, ge) / total);
    res.exact = true;
    return res;
  }
  if (!ties && nx <= exact_limit && ny <= exact_limit) {
    const auto counts = u_distribution(nx, ny);
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    const int u = static_cast<int>(std::lround(res.w));
    double le = 0.0, ge = 0.0;
    for (int k = 0; k <= u; ++k) le += counts[k];
    for (int k = u; k < static_cast<int>(counts.size()); ++k) ge += counts[k];
    res.p = std::min(1.0, 2.0 * std::min(le, ge) / total);
    res.exact = true;
    return res;
  }
  const double mean = nx * ny / 2.0;
  const double var = nx * ny / 12.0 * ((n + 1) - tie_term / (static_cast<double>(n) * (n - 1)));
  if (var <= 0.0) return res;  // every value tied: no evidence either way
  const double d = res.w - mean;
  const double correction = d > 0 ? 0.5 : (d < 0 ? -0.5 : 0.0);
  res.z = (d - correction) / std::sqrt(var);
  res.p = std::min(1.0, 2.0 * normal_cdf(-std::abs(res.z)));
  return res;
}

double rank_biserial(const RankSum& t, std::size_t nx, std::size_t ny) {
  if (nx == 0 || ny == 0) return 0.0;
  return 2.0 * t.w / (static_cast<double>(nx) * static_cast<double>(ny)) - 1.0;
}

std::vector<double> holm(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adj(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    adj[order[k]] = running;
  }
  return adj;
}

}  // namespace evonav::trials
