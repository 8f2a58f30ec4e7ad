// The referee's set-up of each task type, listed once; each is defined in set_up/<type>.cpp, or
// in the type's own folder (src/task_types/<type>/set_up.cpp, listed by the build).
#include <array>
#include <vector>

#include "scenario_builder.hpp"

namespace errand::referee::setup {

SetUpRules answer_set_up();
SetUpRules continue_set_up();
SetUpRules count_set_up();
SetUpRules deliver_set_up();
SetUpRules describe_set_up();
SetUpRules find_object_set_up();
SetUpRules find_person_set_up();
SetUpRules follow_set_up();
SetUpRules grab_set_up();
SetUpRules greet_set_up();
SetUpRules guide_set_up();
SetUpRules hear_set_up();
SetUpRules learn_set_up();
SetUpRules navigate_set_up();
SetUpRules place_set_up();
SetUpRules recognize_set_up();
SetUpRules stop_set_up();
SetUpRules talk_set_up();
SetUpRules tell_info_set_up();
SetUpRules wait_set_up();
std::vector<SetUpRules> task_type_set_ups();  // generated: task_type_set_ups.cpp

const SetUpRules& set_up_rules_of(std::string_view type) {
  static const std::array all{
      answer_set_up(),      continue_set_up(),    count_set_up(),  deliver_set_up(),  describe_set_up(),
      find_object_set_up(), find_person_set_up(), follow_set_up(), grab_set_up(),     greet_set_up(),
      guide_set_up(),       hear_set_up(),        learn_set_up(),  navigate_set_up(),
      place_set_up(),       recognize_set_up(),   stop_set_up(),   talk_set_up(),     tell_info_set_up(),
      wait_set_up()};
  static const std::vector<SetUpRules> in_folders = task_type_set_ups();
  for (const auto& rules : all)
    if (rules.type == type) return rules;
  for (const auto& rules : in_folders)
    if (rules.type == type) return rules;
  static const SetUpRules none{};
  return none;
}

}  // namespace errand::referee::setup
