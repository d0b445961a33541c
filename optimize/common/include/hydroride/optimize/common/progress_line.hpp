// A one-line progress report on stderr, redrawn in place, at most a few times a second.
// Only for people: it is drawn only when stderr is a terminal, so logs and pipes stay
// clean.
#pragma once

#include <chrono>
#include <string>

namespace hydroride::optimize {

class ProgressLine {
 public:
  // enabled = false draws nothing; stderr_is_terminal() is the usual choice.
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  ~ProgressLine() { finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Redraws the line unless it was drawn less than 0.25 s ago (force: draw anyway).
  void update(const std::string& text, bool force = false);
  // Ends the line so later output starts on a fresh one.
  void finish();

  static bool stderr_is_terminal();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::size_t width_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

// "1h02m", "3m05s", "12s": a duration for the progress line.
std::string format_duration(double seconds);

}  // namespace hydroride::optimize
