// Tests of the periodic-signal analysis (analysis/periodic_signal.hpp) on
// synthetic signals of known frequency, amplitude, mean and phase, sampled
// unevenly, with noise, a settling transient, and on signals that are not
// periodic (which must be reported as such).
#include "analysis/periodic_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace eisph {
namespace {

constexpr double pi = std::numbers::pi;

struct Record {
  std::vector<double> t, s;
};

// f sampled from 0 to `end` with steps dt (1 + jitter u), u uniform in [-1, 1] (fixed seed).
Record sample(const std::function<double(double)>& f, double end, double dt, double jitter = 0, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Record r;
  for (double t = 0; t <= end; t += dt * (1 + jitter * u(rng))) {
    r.t.push_back(t);
    r.s.push_back(f(t));
  }
  return r;
}

// A lift-like signal: period 1.9 s (St 0.263 at U = 0.2, D = 0.1), mean 0.3,
// amplitude 0.7, phase 1.1; unevenly sampled (20 +- 6 samples a period), 30 periods.
TEST(PeriodicSignal, FrequencyAmplitudeMeanAndRmsOfAnUnevenlySampledSine) {
  const double T = 1.9, A = 0.7, mean = 0.3;
  const Record r = sample([&](double t) { return mean + A * std::sin(2 * pi * t / T + 1.1); }, 30 * T, T / 20, 0.3);
  const PeriodicSignal p = analyse_periodic_signal(r.t, r.s);
  ASSERT_TRUE(p.periodic) << p.message;
  // The window runs from the first whole period to the last: 29 of 30.
  EXPECT_EQ(p.periods, 29);
  EXPECT_EQ(p.crossings.size(), 30u);
  // Linear interpolation of the crossing is exact to O((omega dt)^3) near a
  // sine's zero, where its curvature vanishes: 1e-4 is ~10x the error seen.
  EXPECT_NEAR(p.period / T, 1.0, 1e-4);
  EXPECT_NEAR(p.frequency * T, 1.0, 1e-4);
  // Extremes refined by a parabola: relative error ~(omega dt)^4/... ~1e-4 at
  // 20 samples a period; the unrefined sample maximum would be off by up to
  // 1 - cos(pi/14) = 2.5 %.
  EXPECT_NEAR(p.amplitude / A, 1.0, 2e-3);
  EXPECT_NEAR(p.mean, mean, 2e-3 * A);  // trapezoid rule over whole periods
  EXPECT_NEAR(p.rms / (A / std::sqrt(2.0)), 1.0, 3e-3);
  EXPECT_NEAR(p.level, mean, 2e-3 * A);
  EXPECT_LT(p.period_spread, 1e-3);
}

// Not quantised to the sampling: 13.37 samples a period, uniform. Counting
// samples between crossings would give the period to +-1 sample, 7 %.
TEST(PeriodicSignal, PeriodIsInterpolatedBetweenSamples) {
  const double T = 1.0;
  const Record r = sample([&](double t) { return std::sin(2 * pi * t / T - 0.4); }, 40 * T, T / 13.37);
  const PeriodicSignal p = analyse_periodic_signal(r.t, r.s);
  ASSERT_TRUE(p.periodic) << p.message;
  EXPECT_NEAR(p.period / T, 1.0, 2e-4);
  EXPECT_LT(p.period_spread, 2e-3);  // each period, not just the fit, within 0.2 %
  EXPECT_NEAR(p.amplitude, 1.0, 5e-3);
}

// Gaussian noise of 1 % of the amplitude: the hysteresis band keeps the
// crossings one a period. The amplitude from extremes is biased up by the
// noise at the peaks (~1-2 sigma): allowed 3 sigma. Per-period amplitudes
// scatter by ~sigma, so the settling test needs a looser tolerance than the
// default 2 % (5 %).
TEST(PeriodicSignal, NoisySignal) {
  const double T = 2.0, sigma = 0.01;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, sigma);
  const Record r = sample([&](double t) { return std::cos(2 * pi * t / T) + noise(rng); }, 30 * T, T / 40);
  PeriodicSignalOptions options;
  options.settle_tolerance = 0.05;
  const PeriodicSignal p = analyse_periodic_signal(r.t, r.s, options);
  ASSERT_TRUE(p.periodic) << p.message;
  EXPECT_GE(p.periods, 25);
  // A crossing time moves by ~sigma / slope = sigma T/(2 pi): 3e-3 T per
  // crossing, over ~28 periods in the least-squares fit: 1e-3 is ample.
  EXPECT_NEAR(p.period / T, 1.0, 1e-3);
  EXPECT_NEAR(p.amplitude, 1.0, 3 * sigma);
  EXPECT_NEAR(p.rms, std::sqrt(0.5 + sigma * sigma), 3e-3);
}

// A growing start-up, A (1 - exp(-t/tau)) sin, tau = 3 periods: the window
// starts only once a period's amplitude is within 2 % of the last one's,
// 1 - exp(-t/tau) > 0.98, t > 3.9 tau = 11.7 periods (allowing 1.7 for the
// test on whole periods).
TEST(PeriodicSignal, SettledPartOnlyAfterAStartUp) {
  const double T = 1.5, A = 0.5, tau = 3 * T;
  const Record r =
      sample([&](double t) { return A * (1 - std::exp(-t / tau)) * std::sin(2 * pi * t / T); }, 40 * T, T / 30, 0.2);
  const PeriodicSignal p = analyse_periodic_signal(r.t, r.s);
  ASSERT_TRUE(p.periodic) << p.message;
  EXPECT_GT(p.t_begin, 10 * T);
  EXPECT_LT(p.t_begin, 16 * T);
  EXPECT_NEAR(p.period / T, 1.0, 1e-4);
  EXPECT_NEAR(p.amplitude / A, 1.0, 0.02);  // the window's mean of 1 - exp(-t/tau) is above 0.98
  EXPECT_LE(p.amplitude_spread, 0.02);
}

// Drag-like: mean 2.1 with a second harmonic of the lift's frequency, over
// the lift's window.
TEST(PeriodicSignal, WindowStatisticsOfTheDragOverTheLiftPeriods) {
  const double T = 1.9;
  const Record cl = sample([&](double t) { return 0.7 * std::sin(2 * pi * t / T); }, 25 * T, T / 25, 0.3);
  std::vector<double> cd;
  for (const double t : cl.t) cd.push_back(2.1 + 0.05 * std::sin(4 * pi * t / T + 0.3));
  const PeriodicSignal p = analyse_periodic_signal(cl.t, cl.s);
  ASSERT_TRUE(p.periodic) << p.message;
  const WindowStatistics w = window_statistics(cl.t, cd, p);
  EXPECT_NEAR(w.mean, 2.1, 1e-4);  // whole periods of the harmonic: its mean is 0 to the trapezoid error
  EXPECT_NEAR(w.amplitude, 0.05, 1e-3);  // 12 samples per drag period: parabola-refined extremes
  EXPECT_NEAR(w.rms, 0.05 / std::sqrt(2.0), 5e-4);
  EXPECT_NEAR(w.max, 2.15, 1e-3);
  EXPECT_NEAR(w.min, 2.05, 1e-3);
  const WindowStatistics none = window_statistics(cl.t, cd, PeriodicSignal{});
  EXPECT_EQ(none.mean, 0.0);
}

TEST(PeriodicSignal, NonPeriodicSignalsAreReportedAsNone) {
  const auto none = [](const Record& r, const char* expected, const PeriodicSignalOptions& o = {}) {
    const PeriodicSignal p = analyse_periodic_signal(r.t, r.s, o);
    EXPECT_FALSE(p.periodic) << p.message;
    EXPECT_NE(p.message.find(expected), std::string::npos) << p.message;
    EXPECT_EQ(p.frequency, 0.0);
    EXPECT_EQ(p.periods, 0);
  };
  // A steady symmetric wake: Cl ~ 1e-6 with round-off wiggles.
  none(sample([](double t) { return 1e-6 * std::sin(37 * t); }, 50, 0.01), "varies by");
  none(sample([](double) { return 3.0; }, 50, 0.01), "varies by");
  // A drift through the level: one crossing, no period.
  none(sample([](double t) { return 0.1 * t - 2; }, 50, 0.01), "no whole period");
  // A decaying oscillation (a wake below the critical Re): 10 % a period.
  none(sample([](double t) { return std::exp(-0.1 * t) * std::sin(2 * pi * t); }, 30, 0.02), "no settled periodic");
  // A growing one (shedding not yet saturated): 5 % a period.
  none(sample([](double t) { return 1e-3 * std::exp(0.05 * t) * std::sin(2 * pi * t); }, 60, 0.02), "no settled periodic");
  // White noise: crossings, but no two alike.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 1);
  none(sample([&](double) { return noise(rng); }, 50, 0.01), "no settled periodic");
  // Three settled periods are fewer than the 4 asked for.
  none(sample([](double t) { return std::sin(2 * pi * t + 0.5); }, 3.9, 0.02), "need 4");
  // Bad records.
  none(Record{{0, 1, 2}, {0, 1, 0}}, "too few");
  none(Record{{0, 1, 2, 3, 4, 5, 6, 6, 8}, {0, 1, 0, -1, 0, 1, 0, -1, 0}}, "not after");
  none(Record{{0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 1, 0, -1, NAN, 1, 0, -1, 0}}, "not finite");
  none(Record{{0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 1}}, "differ in number");
}

}  // namespace
}  // namespace eisph
