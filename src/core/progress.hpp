#pragma once
// A progress line with rate and ETA on stderr for long runs: redrawn in place
// (carriage return) at most every `min_interval` seconds, only when stderr is
// a terminal and the run is not --quiet, so logs and pipes stay clean.
#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace sedrans::core {

class Progress {
 public:
  Progress(std::string what, double total, bool quiet, double min_interval = 0.5)
      : what_(std::move(what)), total_(total), min_interval_(min_interval),
        enabled_(!quiet && ::isatty(STDERR_FILENO)), t0_(std::chrono::steady_clock::now()), last_(t0_) {}
  ~Progress() { finish(); }

  // `done` in the same unit as `total` (e.g. simulated time).
  void update(double done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < min_interval_) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - t0_).count();
    const double rate = el > 0 ? done / el : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%s: %5.1f %% (%.4g / %.4g), %.3g per s, ETA %s   ", what_.c_str(),
                 total_ > 0 ? 100.0 * done / total_ : 0.0, done, total_, rate, clock(eta).c_str());
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (enabled_ && drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
  }
  static std::string clock(double s) {
    char b[32];
    const long t = static_cast<long>(s + 0.5);
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return b;
  }

 private:
  std::string what_;
  double total_, min_interval_;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point t0_, last_;
};

}  // namespace sedrans::core
