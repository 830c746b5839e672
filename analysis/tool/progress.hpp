#pragma once

// Internal to sbtool: progress of a long pass over a run's snapshots on standard error, at most
// once a second and only once a second has gone by, so that short passes print nothing.

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace sbtool {

class Progress {
 public:
  // `enabled` false: silent. By default, progress is shown when standard error is a terminal.
  Progress(std::string what, std::size_t total, bool enabled = isatty(fileno(stderr)) != 0)
      : what_(std::move(what)), total_(total), enabled_(enabled), start_(Clock::now()),
        last_(start_)
  {
  }
  // Item k (0-based) of the pass is done; `detail` says which (for example its step).
  void done(std::size_t k, const std::string &detail)
  {
    const auto now = Clock::now();
    if (!enabled_ || k + 1 >= total_ || now - last_ < std::chrono::seconds(1)) return;
    fmt::print(stderr, "sbtool {}: {}/{} ({}), {:.1f} s\n", what_, k + 1, total_, detail,
               std::chrono::duration<double>(now - start_).count());
    last_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_;
  std::size_t total_;
  bool enabled_;
  Clock::time_point start_, last_;
};

} // namespace sbtool
