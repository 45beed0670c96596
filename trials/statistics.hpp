// Statistics for comparing runs (SPEC 7): quantiles, box-plot summaries and the Wilcoxon rank-sum test.
#pragma once

#include <cstddef>
#include <vector>

namespace evonav::trials {

// Quantile p in [0, 1] by linear interpolation between order statistics (R's type 7, the common default).
double quantile(std::vector<double> v, double p);
inline double median(const std::vector<double>& v) { return quantile(v, 0.5); }

// Box plot as in the paper: quartiles, whiskers at the most extreme data within 1.5 IQR of the box, outliers.
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0, mean = 0;
  double whisker_lo = 0, whisker_hi = 0;
  std::vector<double> outliers;
  int n = 0;
};
BoxStats box_stats(const std::vector<double>& v);

// Two-sided Wilcoxon rank-sum (Mann-Whitney U) test of x against y. Ties get average ranks. Exact p-value when both
// samples have at most `exact_limit` values: twice the smaller tail of the permutation distribution of x's rank sum,
// over every way to split the n values into samples of nx and ny (with ties, of the mid-ranks as they are, so heavy
// ties no longer lean on the normal curve). Larger samples: the normal approximation with tie correction and
// continuity correction.
struct RankSum {
  double w = 0;  // rank sum of x minus nx (nx + 1) / 2, i.e. the Mann-Whitney U of x (R's W)
  double p = 1;  // two-sided p-value
  bool exact = false;
  double z = 0;  // the normal score (approximation only)
};
RankSum wilcoxon_rank_sum(const std::vector<double>& x, const std::vector<double>& y, int exact_limit = 49);

// Rank-biserial correlation of a rank-sum test: 2U / (nx ny) - 1, in [-1, 1]; positive when x tends higher.
double rank_biserial(const RankSum& t, std::size_t nx, std::size_t ny);
// Holm's step-down adjustment of p-values (same order as given).
std::vector<double> holm(const std::vector<double>& p);

}  // namespace evonav::trials
