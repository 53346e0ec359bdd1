#include "app/progress.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>
#include <unistd.h>

namespace eisph {
namespace {

using Clock = std::chrono::steady_clock;

// "12.3 s", "4 min 05 s", "1 h 02 min".
std::string format_duration(double seconds) {
  if (!(seconds > 0)) seconds = 0;
  if (seconds < 59.95) return fmt::format("{:.1f} s", seconds);
  const long total_seconds = std::lround(seconds);
  if (total_seconds < 3600) return fmt::format("{} min {:02} s", total_seconds / 60, total_seconds % 60);
  const long total_minutes = std::lround(seconds / 60);
  return fmt::format("{} h {:02} min", total_minutes / 60, total_minutes % 60);
}

// Erases the bar line (if drawn) so that ordinary output starts on a clean line.
void clear_bar(std::FILE* bar, bool& shown) {
  if (!shown) return;
  fmt::print(bar, "\r\033[K");
  std::fflush(bar);
  shown = false;
}

}  // namespace

ProgressReporter::ProgressReporter(std::FILE* log, std::FILE* bar)
    : log_(log),
      bar_(bar),
      bar_is_terminal_(bar != nullptr && isatty(fileno(bar)) != 0),
      start_(Clock::now()),
      last_bar_(start_) {}

double ProgressReporter::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

double ProgressReporter::fraction_done(const StepReport& report) {
  const double span_t = report.end_time - report.start_time;
  double fraction = span_t > 0 ? std::clamp((report.time - report.start_time) / span_t, 0.0, 1.0) : 0.0;
  const double residual = report.steady_residual;
  if (report.steady_tolerance > 0 && residual > 0 && std::isfinite(residual)) {
    if (first_residual_ <= 0) first_residual_ = residual;
    const double span = std::log(first_residual_ / report.steady_tolerance);
    const double steady = span > 0 ? std::clamp(std::log(first_residual_ / residual) / span, 0.0, 1.0)
                                   : 1.0;
    fraction = std::max(fraction, steady);
  }
  return fraction;
}

void ProgressReporter::log_line(const StepReport& report) {
  if (log_ == nullptr) return;
  clear_bar(bar_, bar_shown_);
  std::string line = fmt::format("Step {}  t = {:.4e}  dt = {:.4e}  steady residual = {:.3e}",
                                 report.step, report.time, report.dt, report.steady_residual);
  if (report.steady_tolerance > 0) line += fmt::format(" (tol {:.0e})", report.steady_tolerance);
  line += report.pressure_iterations > 0
              ? fmt::format("\n  p: {} iterations, residual {:.1e}", report.pressure_iterations,
                            report.pressure_residual)
              : fmt::format("\n  p: direct solve, residual {:.1e}", report.pressure_residual);
  if (report.momentum_iterations >= 0)
    line += fmt::format("   u: {} iterations, residual {:.1e}", report.momentum_iterations, report.momentum_residual);
  const double elapsed = elapsed_seconds();
  line += fmt::format("   elapsed {}", format_duration(elapsed));
  if (const double f = fraction_done(report); f > 0)
    line += fmt::format(", about {} left", format_duration(elapsed * (1 - f) / f));
  if (!report.monitor.empty()) line += "\n  " + report.monitor;
  fmt::print(log_, "{}\n", line);
  std::fflush(log_);
}

void ProgressReporter::update_bar(const StepReport& report) {
  if (!bar_is_terminal_) return;
  const auto now = Clock::now();
  if (bar_shown_ && now - last_bar_ < std::chrono::milliseconds(100)) return;
  last_bar_ = now;

  constexpr int width = 30;
  const double f = fraction_done(report);
  const int filled = std::clamp(static_cast<int>(f * width), 0, width);
  const double elapsed = elapsed_seconds();
  const std::string eta = f > 0 ? format_duration(elapsed * (1 - f) / f) : std::string("?");
  fmt::print(bar_, "\r[{:#<{}}{:.<{}}] {:5.1f}%  step {}  residual {:.2e}  ETA {}\033[K", "", filled,
             "", width - filled, 100 * f, report.step, report.steady_residual, eta);
  std::fflush(bar_);
  bar_shown_ = true;
}

void ProgressReporter::message(const std::string& text) {
  clear_bar(bar_, bar_shown_);
  if (log_ == nullptr) return;
  fmt::print(log_, "{}\n", text);
  std::fflush(log_);
}

void ProgressReporter::finish() { clear_bar(bar_, bar_shown_); }

}  // namespace eisph
