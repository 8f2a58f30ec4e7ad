#include "errand/planner/task_rules.hpp"

#include <vector>

namespace errand::planner {

namespace rules {
// One line per type with rules, defined in rules/<type>.cpp. The types in a folder of their own
// (src/task_types/<type>/planning.cpp) are listed by the build: task_type_rules.cpp.
TaskRules answer_rules();
TaskRules continue_rules();
TaskRules count_rules();
TaskRules deliver_rules();
TaskRules describe_rules();
TaskRules find_object_rules();
TaskRules find_person_rules();
TaskRules follow_rules();
TaskRules grab_rules();
TaskRules greet_rules();
TaskRules guide_rules();
TaskRules hear_rules();
TaskRules learn_rules();
TaskRules navigate_rules();
TaskRules place_rules();
TaskRules recognize_rules();
TaskRules stop_rules();
TaskRules talk_rules();
TaskRules tell_info_rules();
TaskRules wait_rules();
std::vector<TaskRules> task_type_rules();  // generated: task_type_rules.cpp
}  // namespace rules

std::span<const TaskRules> all_rules() {
  static const std::vector<TaskRules> all = [] {
    std::vector<TaskRules> listed{
        rules::answer_rules(),      rules::continue_rules(), rules::count_rules(),
        rules::deliver_rules(),     rules::describe_rules(), rules::find_object_rules(),
        rules::find_person_rules(), rules::follow_rules(),   rules::grab_rules(),
        rules::greet_rules(),       rules::guide_rules(),    rules::hear_rules(),
        rules::learn_rules(),       rules::navigate_rules(), rules::place_rules(),
        rules::recognize_rules(),   rules::stop_rules(),     rules::talk_rules(),
        rules::tell_info_rules(),   rules::wait_rules()};
    for (auto& rules : rules::task_type_rules()) listed.push_back(std::move(rules));
    return listed;
  }();
  return all;
}

const TaskRules* rules_for(std::string_view type) {
  for (const auto& rules : all_rules())
    if (rules.type == type) return &rules;
  return nullptr;
}

const TaskRules& rules_of(std::string_view type) {
  static const TaskRules none{};
  const auto* rules = rules_for(type);
  return rules == nullptr ? none : *rules;
}

}  // namespace errand::planner
