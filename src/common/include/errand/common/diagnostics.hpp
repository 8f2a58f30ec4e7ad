#pragma once
// errand's diagnostics: every message for the person at the terminal (an error, a warning, a
// note, a trace line) goes through spdlog (spdlog::error, spdlog::warn, spdlog::info), one
// logger for the whole code base. A program's main() calls this once: the messages then go to
// standard error as written ("error: cannot read corpus.jsonl"), one a line, from any thread.
// Without it spdlog prints its own time and level before each.

namespace errand {

void print_diagnostics_to_stderr();

}  // namespace errand
