#include "errand/planner/task_rules.hpp"

#include <array>

namespace errand::planner {

namespace rules {
// One line per type with rules, defined in rules/<type>.cpp.
TaskRules answer_rules();
TaskRules count_rules();
TaskRules describe_rules();
TaskRules find_person_rules();
TaskRules follow_rules();
TaskRules greet_rules();
TaskRules guide_rules();
TaskRules hear_rules();
TaskRules learn_rules();
TaskRules open_door_rules();
TaskRules recognize_rules();
TaskRules talk_rules();
TaskRules wait_rules();
}  // namespace rules

const TaskRules* rules_for(std::string_view type) {
  static const std::array all{rules::answer_rules(),    rules::count_rules(),     rules::describe_rules(),
                              rules::find_person_rules(), rules::follow_rules(),  rules::greet_rules(),
                              rules::guide_rules(),
                              rules::hear_rules(),      rules::learn_rules(),     rules::open_door_rules(),
                              rules::recognize_rules(), rules::talk_rules(),      rules::wait_rules()};
  for (const auto& rules : all)
    if (rules.type == type) return &rules;
  return nullptr;
}

}  // namespace errand::planner
