#pragma once
// The planner's words for plans and reports, shared by describe.cpp and the rules of each task
// type (task_rules.hpp), so that every type words its steps alike.

#include <optional>
#include <string>
#include <string_view>

#include "errand/language/frame.hpp"

namespace errand::planner {

// "rubiks_cube" -> "rubiks cube".
[[nodiscard]] std::string readable(std::string_view text);
// " at the kitchen", " to me"; nothing for no place.
[[nodiscard]] std::string place_phrase(const std::string& preposition, const std::string& place);
// "the plate", "a drink", "an object".
[[nodiscard]] std::string thing_of(const std::string& object, const std::string& category);
// "the cup"; "something" when nothing is named.
[[nodiscard]] std::string with_article(const std::string& thing);
// A frame's person as said: "Jane at the sofa", "you", "someone".
[[nodiscard]] std::string person_in_frame(const std::optional<language::PersonRef>& person);

}  // namespace errand::planner
