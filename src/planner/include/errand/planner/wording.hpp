#pragma once
// The planner's words for plans and reports, shared by describe.cpp and the rules of each task
// type (task_rules.hpp), so that every type words its steps alike.

#include <optional>
#include <string>
#include <string_view>

#include <initializer_list>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/tasks/messages.hpp"

namespace errand::planner {

// "rubiks_cube" -> "rubiks cube".
[[nodiscard]] std::string readable(std::string_view text);
// " at the kitchen", " to me"; nothing for no place.
[[nodiscard]] std::string place_phrase(const std::string& preposition, const std::string& place);
// "the plate", "a drink", "an object".
[[nodiscard]] std::string thing_of(const std::string& object, const std::string& category);
// The thing a frame, a step or a question names: its object, else its category (either may be empty).
template <class Named>
[[nodiscard]] const std::string& named_thing(const Named& named) {
  return named.object.empty() ? named.category : named.object;
}
// "the cup"; "something" when nothing is named.
[[nodiscard]] std::string with_article(const std::string& thing);
// "at the kitchen"; "here" for no place.
[[nodiscard]] std::string place_words(const std::string& place);
// The first non-empty result under one of `keys` (skills name their results differently).
[[nodiscard]] std::string first_of(const std::vector<tasks::Parameter>& results, std::initializer_list<std::string_view> keys);
// Whether a description picks out a person (the operator, a name, a gesture, a pose, clothing).
[[nodiscard]] bool identifies(const tasks::PersonDescription& person);
// A frame's person as said: "Jane at the sofa", "you", "someone".
[[nodiscard]] std::string person_in_frame(const std::optional<language::PersonRef>& person);

}  // namespace errand::planner
