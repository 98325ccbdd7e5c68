#include "ltt/stats/t_test.h"

#include <cmath>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/summary.h"
#include "ltt/stats/distributions.h"
#include "ltt/stats/validate.h"

namespace ltt {

TTest PairedTTest(std::span<const double> a, std::span<const double> b) {
  stats_detail::CheckSameLength("PairedTTest", a.size(), b.size());
  stats_detail::CheckSample("PairedTTest", "a", a, 2);
  stats_detail::CheckSample("PairedTTest", "b", b, 2);
  std::vector<double> differences(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) differences[i] = a[i] - b[i];
  const Summary d = Summarize(differences);
  if (d.sd == 0.0) {
    throw Error("PairedTTest: every difference a[i] - b[i] is " +
                stats_detail::FormatNumber(d.mean) +
                " (zero variance), expected differences that vary");
  }
  TTest r;
  r.estimate = d.mean;
  r.standard_error = d.sd / std::sqrt(static_cast<double>(differences.size()));
  r.t = r.estimate / r.standard_error;
  r.df = static_cast<double>(differences.size() - 1);
  r.p = StudentTPValues(r.t, r.df);
  return r;
}

TTest WelchTTest(std::span<const double> a, std::span<const double> b) {
  stats_detail::CheckSample("WelchTTest", "a", a, 2);
  stats_detail::CheckSample("WelchTTest", "b", b, 2);
  const Summary sa = Summarize(a);
  const Summary sb = Summarize(b);
  const auto na = static_cast<double>(a.size());
  const auto nb = static_cast<double>(b.size());
  // squared standard errors of the two means
  const double va = sa.sd * sa.sd / na;
  const double vb = sb.sd * sb.sd / nb;
  if (va + vb == 0.0) {
    throw Error("WelchTTest: both samples have zero variance (a is all " +
                stats_detail::FormatNumber(sa.mean) + ", b is all " +
                stats_detail::FormatNumber(sb.mean) + "), expected at least one that varies");
  }
  TTest r;
  r.estimate = sa.mean - sb.mean;
  r.standard_error = std::sqrt(va + vb);
  r.t = r.estimate / r.standard_error;
  r.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  r.p = StudentTPValues(r.t, r.df);
  return r;
}

}  // namespace ltt
