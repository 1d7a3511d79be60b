#pragma once
// Progress lines on stderr for long runs: rewritten in place on a terminal, one line every few
// seconds otherwise (logs, CI), so neither floods.
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <string>

namespace pendular::cli {

class ProgressLine {
 public:
  explicit ProgressLine(double every_seconds = 2.0)
      : every_(every_seconds), terminal_(isatty(STDERR_FILENO) != 0), start_(Clock::now()), last_(start_) {}

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // Shows `text` if enough time passed since the last line (always when `force`).
  void update(const std::string& text, bool force = false) {
    const auto now = Clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < (terminal_ ? 0.2 : every_)) return;
    last_ = now;
    shown_ = true;
    if (terminal_)
      fmt::print(stderr, "\r{:<100}", text);
    else
      fmt::print(stderr, "{}\n", text);
  }
  void finish() {
    if (terminal_ && shown_) fmt::print(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  double every_;
  bool terminal_;
  bool shown_ = false;
  Clock::time_point start_, last_;
};

}  // namespace pendular::cli
