#pragma once
// Progress of long work (an eval over a corpus, a batch of files) on standard error: done / total,
// rate, elapsed time, ETA and, where items can fail, the running success rate, redrawn in place a
// few times a second. It is silent when standard error is not a terminal (a log file, a pipe, CI)
// and when the user asked for --quiet, so it never mixes into --json output or captured logs.
//
// Calling it from a command is three lines:
//
//   errand::Progress progress("eval run", corpus.lines.size(), options.quiet);
//   for (...) { ...; progress.step(ok); }     // step() without an argument: nothing to count as success
//   progress.finish();                        // or let the destructor do it
//
// step() costs a counter update and, when shown, one clock read (tens of nanoseconds; a redraw
// at most every 1/8 s), so it can be called once per item of any loop
// (bench/common/progress_bench.cpp measures it against an eval run).
// Not thread-safe: call it from the thread that does the work.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

namespace errand {

// What the display shows at one moment.
struct ProgressState {
  std::string label;
  std::size_t done = 0;
  std::size_t total = 0;      // 0: unknown (no percentage, no ETA)
  std::size_t succeeded = 0;  // of `counted`
  std::size_t counted = 0;    // steps that said whether they succeeded
  double elapsed_seconds = 0.0;
  std::string figure;         // a running figure of the work's own, e.g. "mean 1205" (GPSR scores)
};

// One line of progress, without the carriage return, e.g.
// "eval run  523/1964  26.6%  31.2/s  elapsed 0:16  ETA 0:46  ok 78.3%", then the figure if any.
[[nodiscard]] std::string format_progress(const ProgressState& state);

// "0:07", "12:34", "1:02:03".
[[nodiscard]] std::string format_duration(double seconds);

class Progress {
 public:
  // Shows nothing when quiet or when `out` is not a terminal.
  Progress(std::string label, std::size_t total, bool quiet, std::FILE* out = stderr);
  // Always draws on `out` (tests; a caller that has decided itself).
  static Progress always(std::string label, std::size_t total, std::FILE* out);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  Progress(Progress&& other) noexcept;
  Progress& operator=(Progress&&) = delete;
  ~Progress();

  // One item done; `succeeded` counts it towards the running success rate.
  void step(std::optional<bool> succeeded = std::nullopt) {
    ++state_.done;
    if (succeeded) {
      ++state_.counted;
      state_.succeeded += *succeeded ? 1 : 0;
    }
    if (out_ != nullptr) maybe_draw();
  }
  void set_total(std::size_t total) { state_.total = total; }
  // The running figure shown after the success rate, for work whose measure is not a rate.
  void set_figure(std::string figure) { state_.figure = std::move(figure); }
  // Draws the final figures and ends the line. Called once; later calls do nothing.
  void finish();

  [[nodiscard]] bool shown() const { return out_ != nullptr; }
  [[nodiscard]] const ProgressState& state() const { return state_; }

 private:
  Progress(std::string label, std::size_t total, std::FILE* out);
  void maybe_draw();
  void draw();

  ProgressState state_;
  std::FILE* out_ = nullptr;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_drawn_;
  bool drawn_ = false;
};

}  // namespace errand
