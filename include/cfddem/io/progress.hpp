// SPDX-License-Identifier: MIT
/// @file progress.hpp  Progress output for long runs: a bar with elapsed time and ETA on a terminal,
/// plain periodic lines otherwise (log files, CI).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace cfddem::io {

/// Reports the fraction done of a run. Call update(done) as often as you like: it prints only when
/// the shown state changes (a bar redraw at most every 0.2 s on a terminal, a line every
/// @p line_every_percent percent otherwise), so calling it every step costs a clock read.
class Progress {
 public:
  /// @param label   printed in front of every line
  /// @param total   the amount of work at 100 % (steps, simulated seconds, ...), > 0
  /// @param stream  where to print (stderr by default, so stdout stays clean for results)
  /// @param start   the amount already done when this run began (a restarted run): the ETA is the
  ///                rate since then applied to what is left
  Progress(std::string label, double total, std::FILE* stream = stderr, double line_every_percent = 10.0,
           double start = 0.0)
      : label_(std::move(label)),
        total_(total > 0.0 ? total : 1.0),
        start_frac_(std::clamp(start / total_, 0.0, 1.0)),
        stream_(stream),
        terminal_(::isatty(::fileno(stream)) != 0),
        line_every_(line_every_percent),
        start_(Clock::now()),
        last_draw_(start_) {}

  /// Records that @p done of total is finished; @p note is appended to the line (e.g. "KE 1e-9 J").
  void update(double done, const std::string& note = {}) {
    const double frac = std::clamp(done / total_, 0.0, 1.0);
    const auto now = Clock::now();
    if (terminal_) {
      if (frac < 1.0 && now - last_draw_ < std::chrono::milliseconds(200)) return;
      last_draw_ = now;
      constexpr int width = 30;
      const int filled = static_cast<int>(frac * width);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::fprintf(stream_, "\r%s [%s] %5.1f%%  elapsed %s  eta %s  %s\033[K", label_.c_str(), bar.c_str(),
                   100.0 * frac, format_seconds(elapsed()).c_str(), format_seconds(eta(frac)).c_str(),
                   note.c_str());
      if (frac >= 1.0) std::fprintf(stream_, "\n");
      std::fflush(stream_);
    } else {
      const double pct = 100.0 * frac;
      if (pct + 1e-12 < next_line_pct_ && frac < 1.0) return;
      if (frac >= 1.0 && finished_) return;
      finished_ = frac >= 1.0;
      next_line_pct_ = (std::floor(pct / line_every_) + 1.0) * line_every_;
      std::fprintf(stream_, "%s %5.1f%%  elapsed %s  eta %s  %s\n", label_.c_str(), pct,
                   format_seconds(elapsed()).c_str(), format_seconds(eta(frac)).c_str(), note.c_str());
      std::fflush(stream_);
    }
  }

  /// Wall time since construction [s].
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }

  /// Time left [s] when the fraction done went from @p start_frac to @p frac in @p elapsed seconds:
  /// the rate since the start applied to what is left (infinite before any progress).
  [[nodiscard]] static double eta_seconds(double elapsed, double frac, double start_frac = 0.0) noexcept {
    return frac > start_frac ? elapsed * (1.0 - frac) / (frac - start_frac) : INFINITY;
  }

  /// "1h02m03s" / "2m03s" / "3.4s".
  static std::string format_seconds(double s) {
    if (!std::isfinite(s)) return "?";
    char buf[32];
    if (s < 60.0) {
      std::snprintf(buf, sizeof buf, "%.1fs", s);
    } else if (s < 3600.0) {
      std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
    } else {
      std::snprintf(buf, sizeof buf, "%dh%02dm%02ds", int(s) / 3600, (int(s) / 60) % 60, int(s) % 60);
    }
    return buf;
  }

 private:
  using Clock = std::chrono::steady_clock;
  [[nodiscard]] double eta(double frac) const { return eta_seconds(elapsed(), frac, start_frac_); }

  std::string label_;
  double total_;
  double start_frac_;
  std::FILE* stream_;
  bool terminal_;
  double line_every_;
  double next_line_pct_ = 0.0;
  bool finished_ = false;
  Clock::time_point start_, last_draw_;
};

}  // namespace cfddem::io
