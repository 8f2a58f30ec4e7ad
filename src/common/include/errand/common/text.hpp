#pragma once
// Text helpers used wherever names are compared. errand treats names case-insensitively, with
// '_', '-' and spaces alike ("hand_towel", "Hand-Towel" and "hand towel" are the same name), as
// the command-frames spec says.

#include <string>
#include <string_view>
#include <vector>

namespace errand {

// Lower case, '_' and '-' to spaces, runs of white space folded to one, trimmed.
[[nodiscard]] std::string normalize_name(std::string_view text);

// True when normalize_name(a) == normalize_name(b), without allocating.
[[nodiscard]] bool same_name(std::string_view a, std::string_view b);

// Splits on white space, dropping empty pieces.
[[nodiscard]] std::vector<std::string> split_words(std::string_view text);

[[nodiscard]] std::string to_lower(std::string_view text);
[[nodiscard]] std::string_view trim(std::string_view text);
// The lines of `text` that are not blank, trimmed ("go to the kitchen\n\n say hello " -> two).
[[nodiscard]] std::vector<std::string> non_blank_lines(std::string_view text);

}  // namespace errand
