#include "errand/common/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <utility>

namespace errand {

namespace {

constexpr auto redraw_every = std::chrono::milliseconds(125);

bool is_terminal(std::FILE* out) { return out != nullptr && ::isatty(::fileno(out)) == 1; }

std::string percent(double share) {
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * share);
  return text;
}

}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  auto whole = static_cast<long long>(seconds + 0.5);
  char text[32];
  if (whole >= 3600) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", whole / 3600, whole / 60 % 60, whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", whole / 60, whole % 60);
  }
  return text;
}

std::string format_progress(const ProgressState& state) {
  std::string line = state.label + "  " + std::to_string(state.done);
  if (state.total > 0) {
    line += "/" + std::to_string(state.total) + "  " +
            percent(static_cast<double>(state.done) / static_cast<double>(state.total));
  }
  double rate = state.elapsed_seconds > 0 ? static_cast<double>(state.done) / state.elapsed_seconds : 0.0;
  char text[32];
  if (rate >= 10 || rate == 0) {
    std::snprintf(text, sizeof text, "%.0f/s", rate);
  } else {
    std::snprintf(text, sizeof text, "%.2f/s", rate);
  }
  line += std::string("  ") + text + "  elapsed " + format_duration(state.elapsed_seconds);
  if (state.total > 0 && state.done < state.total) {
    line += "  ETA ";
    line +=
        rate > 0 ? format_duration(static_cast<double>(state.total - state.done) / rate) : std::string("?");
  }
  if (state.counted > 0) {
    line += "  ok " + percent(static_cast<double>(state.succeeded) / static_cast<double>(state.counted));
  }
  if (!state.figure.empty()) line += "  " + state.figure;
  return line;
}

Progress::Progress(std::string label, std::size_t total, std::FILE* out)
    : out_(out), started_(std::chrono::steady_clock::now()), last_drawn_(started_) {
  state_.label = std::move(label);
  state_.total = total;
}

Progress::Progress(std::string label, std::size_t total, bool quiet, std::FILE* out)
    : Progress(std::move(label), total, quiet || !is_terminal(out) ? nullptr : out) {}

Progress Progress::always(std::string label, std::size_t total, std::FILE* out) {
  return Progress(std::move(label), total, out);
}

Progress::Progress(Progress&& other) noexcept
    : state_(std::move(other.state_)),
      out_(std::exchange(other.out_, nullptr)),
      started_(other.started_),
      last_drawn_(other.last_drawn_),
      drawn_(other.drawn_) {}

Progress::~Progress() { finish(); }

void Progress::maybe_draw() {
  auto now = std::chrono::steady_clock::now();
  // The first item draws at once, so a slow first step still shows the line.
  if (drawn_ && now - last_drawn_ < redraw_every) return;
  last_drawn_ = now;
  draw();
}

void Progress::draw() {
  state_.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  // \r and "erase to end of line": the line is redrawn in place, however long the last one was.
  std::fprintf(out_, "\r%s\033[K", format_progress(state_).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void Progress::finish() {
  if (out_ == nullptr) return;
  draw();
  std::fputc('\n', out_);
  std::fflush(out_);
  out_ = nullptr;
}

}  // namespace errand
