// Run-time progress: OpenFOAM-style log lines and a live progress bar on a terminal.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace eisph {

// What the solver reports after a step.
struct StepReport {
  long step = 0;
  double time = 0, dt = 0, end_time = 0;
  double start_time = 0;           // simulated time at this run's start (a restart: the checkpoint's)
  double steady_residual = 0;      // max|u^{n+1}-u^n| L/(dt U^2)
  double steady_tolerance = 0;     // 0: no steady stop
  int pressure_iterations = 0;     // 0 for a direct solve
  double pressure_residual = 0;    // relative residual of the pressure solve
  int momentum_iterations = -1;    // semi-implicit momentum: Krylov iterations (-1: explicit)
  double momentum_residual = 0;
  std::string monitor;             // more to log (mass balance, forces): a line of its own when set
};

// log_line(): one line to `log` (stdout by default) such as
//   Step 1200  t = 3.6000e+00  dt = 3.0000e-03  steady residual = 1.234e-03 (tol 1e-05)
//     p: 12 iterations, residual 3.1e-11   elapsed 12.3 s, about 45 s left
// The estimate of the time left takes the larger of the two progress measures
// of this run (simulated time from start_time to end_time: a restarted run
// counts from its checkpoint's time;
// and log10 of the steady residual between its first value and the tolerance).
// When `bar` is a terminal (isatty), update_bar() redraws one line in place
// with \r (a bar, percent, step, residual, ETA) at most 10 times a second; log
// lines clear the bar first so the two never garble each other. With no
// terminal, update_bar() does nothing.
class ProgressReporter {
 public:
  explicit ProgressReporter(std::FILE* log = stdout, std::FILE* bar = stderr);
  void log_line(const StepReport& report);
  void update_bar(const StepReport& report);
  void message(const std::string& text);  // a plain line (clears the bar first)
  void finish();                          // clears the bar line
  double elapsed_seconds() const;
  // The fraction of this run done at `report`, in [0, 1] (the larger of the two measures above).
  double fraction_done(const StepReport& report);

 private:
  std::FILE* log_;
  std::FILE* bar_;
  bool bar_is_terminal_;
  bool bar_shown_ = false;
  std::chrono::steady_clock::time_point start_, last_bar_;
  double first_residual_ = -1;
};

}  // namespace eisph
