#include "analysis/periodic_signal.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <fmt/core.h>

namespace eisph {

namespace {

using Span = std::span<const double>;

// s at time x by linear interpolation (x within [t.front(), t.back()]).
double value_at(Span t, Span s, double x) {
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return s.front();
  if (it == t.end()) return s.back();
  const auto j = static_cast<std::size_t>(it - t.begin());
  const double w = (x - t[j - 1]) / (t[j] - t[j - 1]);
  return (1 - w) * s[j - 1] + w * s[j];
}

// The integral over [a, b] of f(s), s piecewise linear between samples, by
// the trapezoid rule on the samples inside and the interpolated ends.
template <class F>
double integral(Span t, Span s, double a, double b, F f) {
  double sum = 0, x0 = a, y0 = f(value_at(t, s, a));
  for (auto j = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), a) - t.begin()); j < t.size() && t[j] < b; ++j) {
    const double y = f(s[j]);
    sum += 0.5 * (y0 + y) * (t[j] - x0);
    x0 = t[j];
    y0 = y;
  }
  return sum + 0.5 * (y0 + f(value_at(t, s, b))) * (b - x0);
}

// The extreme (largest with sign 1, smallest with -1) of s over the samples
// in [a, b], refined by the parabola through the extreme sample and its
// neighbours when that parabola peaks between them.
double extreme(Span t, Span s, double a, double b, double sign) {
  std::size_t best = t.size();
  for (auto j = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), a) - t.begin()); j < t.size() && t[j] <= b; ++j)
    if (best == t.size() || sign * s[j] > sign * s[best]) best = j;
  if (best == t.size()) return value_at(t, s, 0.5 * (a + b));
  if (best == 0 || best + 1 >= t.size()) return s[best];
  const double h0 = t[best - 1] - t[best], h2 = t[best + 1] - t[best];
  const double d0 = s[best - 1] - s[best], d2 = s[best + 1] - s[best];
  const double det = h0 * h2 * (h2 - h0);
  const double b1 = (d0 * h2 * h2 - d2 * h0 * h0) / det;
  const double a2 = (d2 * h0 - d0 * h2) / det;
  if (!(sign * a2 < 0)) return s[best];
  const double x = -b1 / (2 * a2);
  if (x < h0 || x > h2) return s[best];
  return s[best] - b1 * b1 / (4 * a2);
}

// Upward crossings of level c: below c - h, then above c + h; the time is
// interpolated between the last sample below c and the next.
std::vector<double> upward_crossings(Span t, Span s, double c, double h) {
  std::vector<double> times;
  int state = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (s[i] < c - h) {
      state = -1;
    } else if (s[i] > c + h) {
      if (state == -1) {
        std::size_t j = i - 1;
        while (s[j] >= c) --j;  // stops: the signal was below c - h since it was last above c + h
        times.push_back(t[j] + (c - s[j]) / (s[j + 1] - s[j]) * (t[j + 1] - t[j]));
      }
      state = 1;
    }
  }
  return times;
}

struct Pass {
  std::vector<double> crossings;
  std::vector<double> lengths, amplitudes;  // per period
  int first = 0;                            // first period of the settled window
  int settled = 0;                          // periods in it
};

Pass one_pass(Span t, Span s, double c, double h, double tolerance) {
  Pass pass;
  pass.crossings = upward_crossings(t, s, c, h);
  const auto& x = pass.crossings;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    pass.lengths.push_back(x[i + 1] - x[i]);
    pass.amplitudes.push_back(0.5 * (extreme(t, s, x[i], x[i + 1], 1) - extreme(t, s, x[i], x[i + 1], -1)));
  }
  const int m = static_cast<int>(pass.lengths.size());
  if (m == 0) return pass;
  const double p_last = pass.lengths.back(), a_last = pass.amplitudes.back();
  int k = m - 1;
  while (k > 0 && std::abs(pass.lengths[static_cast<std::size_t>(k - 1)] / p_last - 1) <= tolerance &&
         std::abs(pass.amplitudes[static_cast<std::size_t>(k - 1)] / a_last - 1) <= tolerance)
    --k;
  pass.first = k;
  pass.settled = m - k;
  return pass;
}

}  // namespace

PeriodicSignal analyse_periodic_signal(Span t, Span s, const PeriodicSignalOptions& options) {
  PeriodicSignal r;
  if (t.size() != s.size()) {
    r.message = "no periodic signal: times and values differ in number";
    return r;
  }
  if (t.size() < 8) {
    r.message = fmt::format("no periodic signal: {} samples are too few", t.size());
    return r;
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(s[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
      r.message = fmt::format("no periodic signal: sample {} (t = {}, value {}) is not finite or not after the one before",
                              i, t[i], s[i]);
      return r;
    }
  }
  // The second half of the record (in time) sets the level and the band.
  const double t_half = 0.5 * (t.front() + t.back());
  const auto half = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t_half) - t.begin());
  const auto [lo, hi] = std::minmax_element(s.begin() + static_cast<std::ptrdiff_t>(half), s.end());
  const double half_range = 0.5 * (*hi - *lo);
  if (!(half_range >= options.min_amplitude)) {
    r.message = fmt::format("no periodic signal: over the second half of the record (t >= {:.6g}) the signal varies by "
                            "+-{:.3g} only, below the {:.3g} of an oscillation", t_half, half_range, options.min_amplitude);
    return r;
  }
  const double h = options.hysteresis * half_range;
  const int need = std::max(2, options.min_periods);
  double level = 0.5 * (*hi + *lo);
  Pass pass = one_pass(t, s, level, h, options.settle_tolerance);
  r.crossings_found = static_cast<int>(pass.crossings.size());
  if (pass.settled >= need) {  // again about the window's mean
    const double a = pass.crossings[static_cast<std::size_t>(pass.first)], b = pass.crossings.back();
    const double mean = integral(t, s, a, b, [](double y) { return y; }) / (b - a);
    Pass second = one_pass(t, s, mean, h, options.settle_tolerance);
    if (second.settled >= need) {
      pass = std::move(second);
      level = mean;
      r.crossings_found = static_cast<int>(pass.crossings.size());
    }
  }
  r.level = level;
  if (pass.settled < need) {
    if (pass.lengths.empty()) {
      r.message = fmt::format("no periodic signal: {} upward crossing{} of the level {:.6g} (the band +-{:.3g} about it "
                              "crossed), no whole period", pass.crossings.size(), pass.crossings.size() == 1 ? "" : "s",
                              level, h);
      return r;
    }
    const std::size_t m = pass.lengths.size();
    std::string change;
    if (m >= 2)
      change = fmt::format("; the last period's length differs from the one before by {:+.2g} % and its amplitude by {:+.2g} %",
                           100 * (pass.lengths[m - 1] / pass.lengths[m - 2] - 1),
                           100 * (pass.amplitudes[m - 1] / pass.amplitudes[m - 2] - 1));
    r.message = fmt::format("no settled periodic signal: {} whole period{} found, only the last {} agree{} within {:g} % "
                            "(need {}){}", m, m == 1 ? "" : "s", pass.settled, pass.settled == 1 ? "s" : "",
                            100 * options.settle_tolerance, need, change);
    return r;
  }
  r.periodic = true;
  r.periods = pass.settled;
  r.crossings.assign(pass.crossings.begin() + pass.first, pass.crossings.end());
  r.t_begin = r.crossings.front();
  r.t_end = r.crossings.back();
  // Least-squares slope of the crossing times against their index.
  const double n = static_cast<double>(r.crossings.size());
  double k_mean = 0.5 * (n - 1), x_mean = 0;
  for (const double x : r.crossings) x_mean += x / n;
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    sxy += (static_cast<double>(k) - k_mean) * (r.crossings[k] - x_mean);
    sxx += (static_cast<double>(k) - k_mean) * (static_cast<double>(k) - k_mean);
  }
  r.period = sxy / sxx;
  r.frequency = 1 / r.period;
  const double length = r.t_end - r.t_begin;
  r.mean = integral(t, s, r.t_begin, r.t_end, [](double y) { return y; }) / length;
  r.rms = std::sqrt(integral(t, s, r.t_begin, r.t_end, [m = r.mean](double y) { return (y - m) * (y - m); }) / length);
  const double p_last = pass.lengths.back(), a_last = pass.amplitudes.back();
  for (std::size_t k = static_cast<std::size_t>(pass.first); k < pass.lengths.size(); ++k) {
    r.amplitude += pass.amplitudes[k] / r.periods;
    r.period_spread = std::max(r.period_spread, std::abs(pass.lengths[k] / p_last - 1));
    r.amplitude_spread = std::max(r.amplitude_spread, std::abs(pass.amplitudes[k] / a_last - 1));
  }
  r.message = fmt::format("periodic: {} periods from t = {:.6g} to {:.6g} s, period {:.6g} s (lengths within {:.2g} %), "
                          "amplitude {:.4g} (within {:.2g} %)", r.periods, r.t_begin, r.t_end, r.period,
                          100 * r.period_spread, r.amplitude, 100 * r.amplitude_spread);
  return r;
}

WindowStatistics window_statistics(Span t, Span s, const PeriodicSignal& window) {
  WindowStatistics w;
  if (!window.periodic || window.crossings.size() < 2 || t.size() != s.size() || t.size() < 3) return w;
  const double a = window.t_begin, b = window.t_end;
  w.mean = integral(t, s, a, b, [](double y) { return y; }) / (b - a);
  w.rms = std::sqrt(integral(t, s, a, b, [m = w.mean](double y) { return (y - m) * (y - m); }) / (b - a));
  w.min = extreme(t, s, a, b, -1);
  w.max = extreme(t, s, a, b, 1);
  const auto& x = window.crossings;
  for (std::size_t k = 0; k + 1 < x.size(); ++k)
    w.amplitude += 0.5 * (extreme(t, s, x[k], x[k + 1], 1) - extreme(t, s, x[k], x[k + 1], -1)) /
                   static_cast<double>(x.size() - 1);
  return w;
}

}  // namespace eisph
