// Analysis of a periodic signal sampled at arbitrary (increasing) times: the
// lift and drag histories of vortex shedding (app/run_case.cpp writes the
// result into summary.json under "shedding").
//
// analyse_periodic_signal(t, s):
//   1. level c: the mid-range of the second half of the record (then, in a
//      second pass, the mean over the settled window found by the first);
//   2. upward crossings of c, with hysteresis: the signal must go below
//      c - h and then above c + h (h = hysteresis x the half range of the
//      second half) for a crossing to count, so noise near c makes no extra
//      crossings; the crossing time is interpolated linearly between the two
//      samples around c, so the period is not quantised to the sampling;
//   3. per period (between consecutive crossings): its length and its
//      amplitude, half of max - min, each extreme refined by the parabola
//      through the extreme sample and its two neighbours;
//   4. the settled window: going back from the last whole period, the
//      periods whose length and amplitude agree with the last one's within
//      settle_tolerance; at least min_periods of them, else no periodic
//      signal (`periodic` false and `message` says why);
//   5. over the window: the period from a least-squares line through the
//      crossing times, the time mean, the rms about it (trapezoid rule, the
//      window's ends interpolated) and the mean of the periods' amplitudes.
// window_statistics(t, s, result) gives mean, amplitude and rms of another
// signal (the drag) over the same window and periods.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace eisph {

struct PeriodicSignalOptions {
  // Half the peak-to-peak range of the second half of the record below
  // this: no oscillation (units of the signal; Cl of a steady symmetric wake
  // is ~1e-6, a shedding wake's ~0.1-1).
  double min_amplitude = 1e-3;
  // Relative agreement of a period's length and amplitude with the last
  // period's for it to belong to the settled window.
  double settle_tolerance = 0.02;
  int min_periods = 4;      // whole periods the settled window needs, >= 2
  double hysteresis = 0.25; // half-width of the crossing band / half range, in (0, 1)
};

struct PeriodicSignal {
  bool periodic = false;
  std::string message;             // what was found, or why no periodic signal was
  int periods = 0;                 // whole periods in the settled window
  std::vector<double> crossings;   // upward crossing times bounding them (periods + 1)
  double t_begin = 0, t_end = 0;   // the window: first and last of those crossings
  double period = 0, frequency = 0;
  double level = 0;                // c, the crossing level
  double mean = 0, amplitude = 0, rms = 0;  // of the signal over the window
  double period_spread = 0, amplitude_spread = 0;  // max relative deviation from the last period's, in the window
  int crossings_found = 0;         // upward crossings in the whole record
};

struct WindowStatistics {
  double mean = 0;       // time mean over the window
  double amplitude = 0;  // mean over the window's periods of half max - min (extremes refined)
  double rms = 0;        // about the mean
  double min = 0, max = 0;
};

// t strictly increasing, t and s finite and of equal length; otherwise (or
// with fewer than 8 samples) the result is not periodic and says why.
PeriodicSignal analyse_periodic_signal(std::span<const double> t, std::span<const double> s,
                                       const PeriodicSignalOptions& options = {});

// Statistics of s over the window and periods of `window` (periodic only;
// else all zero).
WindowStatistics window_statistics(std::span<const double> t, std::span<const double> s, const PeriodicSignal& window);

}  // namespace eisph
