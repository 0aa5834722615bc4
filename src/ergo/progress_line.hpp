// progress_line.hpp — one line on standard error, redrawn in place, saying how a long search goes (a terminal only, after a second).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>

namespace ergo {

class Interp;

// The line is drawn only when standard error is a terminal and the search
// has run for more than a second, then redrawn at most four times a second.
// It is drawn where the cursor is, which is saved and restored around it,
// so that what the program prints next starts where it would have; clear()
// erases it. One line at a time: a search inside another one draws none
// while the outer one's is live (ErgoState::progress_line_live). Invariant: `shown_` is true exactly when text of ours is on
// the screen after the cursor.
class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;

  ProgressLine(Interp& I, const char* who, bool wanted);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  // One more step; the search is now `depth` deep. Looks at the clock
  // every few thousand steps.
  void step(size_t depth) {
    ++steps_;
    if (--until_tick_ <= 0) tick(depth);
  }
  uint64_t steps() const { return steps_; }
  // What the line says besides steps and depth, such as the plan size tried.
  void set_detail(std::string detail) { detail_ = std::move(detail); }
  // Erase the line, if it is shown.
  void clear();

 private:
  static constexpr int64_t kTickSteps = 4096;
  void tick(size_t depth);

  Interp& I;
  const char* who_;
  bool enabled_;
  bool shown_ = false;
  uint64_t steps_ = 0;
  int64_t until_tick_ = kTickSteps;
  std::string detail_;
  Clock::time_point start_, last_draw_;
};

}  // namespace ergo
