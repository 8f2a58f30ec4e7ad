// The planner's rules for count and describe: look at the place said (the robot goes there), then
// tell the operator what was seen ("There are 3 drinks on the counter").
// The counts other types insert ("find two lemons", "is there milk in the fridge?", "bring me all
// the drinks") are planned here too (FramePlanning::count_objects, count_twice).
#include <algorithm>
#include <cstdlib>
#include <optional>

#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {
constexpr const char* count_type = "count";
}  // namespace

PlanStep& FramePlanning::count_objects(tasks::TaskInfo info, StepOrigin origin, std::string note) {
  info.type = count_type;
  if (tasks::find_parameter(info.parameters, "what") == nullptr)
    tasks::set_parameter(info.parameters, "what", "objects");
  return add_step(std::move(info), origin, std::move(note));
}

void FramePlanning::count_twice(tasks::TaskInfo info, const std::string& why) {
  info.type = count_type;
  tasks::TaskInfo again = info;
  add_step(std::move(info), StepOrigin::command, why);
  auto& second = add_step(std::move(again), StepOrigin::inserted, "a second look: one look overlooks things");
  second.second_look = true;
}

namespace rules {

namespace {

void plan_observation(const language::Frame& frame, FramePlanning& planning) {
  if (!frame.at.empty() &&
      !planning.go_to(frame.at, "the " + frame.task + " looks at the " + frame.at, frame.task))
    return;
  const auto& belief = planning.belief();
  tasks::TaskInfo info;
  info.type = frame.task;
  info.category = frame.category;
  info.location = frame.at.empty() ? (belief.location.empty() ? belief.room : belief.location) : frame.at;
  if (frame.person) info.person = to_person_description(*frame.person);
  if (!frame.what.empty()) tasks::set_parameter(info.parameters, "what", frame.what);
  if (!frame.property.empty()) tasks::set_parameter(info.parameters, "property", frame.property);
  planning.add_step(std::move(info));
  planning.report_to(operator_person(), frame.task, "");
}

std::string count_frame(const language::Frame& frame) {
  std::string what = frame.what == "persons"
                         ? (frame.person ? describe_person(to_person_description(*frame.person)) + "s"
                                         : std::string("people"))
                         : (frame.category.empty() ? std::string("objects") : frame.category + "s");
  return "count the " + what + place_phrase("at", frame.at);
}
std::string describe_frame_words(const language::Frame& frame) {
  return "tell the " + frame.property + " " +
         (frame.category.empty() ? std::string("object") : frame.category) + place_phrase("on", frame.at);
}

std::string count_step(const tasks::TaskInfo& info) {
  const auto what_param = tasks::parameter_or(info.parameters, "what");
  std::string what = !info.category.empty() ? info.category + "s"
                     : !info.object.empty()
                         ? info.object + "s"
                         : (what_param == "persons" ? std::string("people") : std::string("objects"));
  if (what_param == "persons")
    what = info.person.empty() ? std::string("people") : describe_person(info.person) + "s";
  return "count the " + what + place_phrase("at", info.location);
}
std::string describe_step_words(const tasks::TaskInfo& info) {
  return "find the " + tasks::parameter_or(info.parameters, "property") + " " +
         (info.category.empty() ? std::string("object") : info.category) + place_phrase("on", info.location);
}

// What a count saw, in the sentence the report tells: the answer to "is there ...?" (none seen is
// "no", not a failure), to "what is on ...?" (every thing seen there, by name), or how many.
std::string tell_count(const Observed& observed) {
  const auto& results = observed.results;
  const auto& seen = observed.seen;
  const auto info = tasks::parameter_or(observed.report.parameters, "info");
  const bool persons = tasks::parameter_or(seen.parameters, "what") == "persons";
  if (info == "presence") {
    auto count = first_of(results, {"count", "number"});
    auto place = (persons ? "in the " : "on the ") + seen.location;
    if (persons) {
      auto who = seen.person;
      who.at.clear();
      auto named = describe_person(who);
      if (count.empty() || count == "0") return "No, I did not see " + named + " " + place;
      return "Yes, " + named + " is " + place;
    }
    std::string what = seen.object.empty() ? seen.category : seen.object;
    if (count.empty() || count == "0") return "No, I did not see any " + what + " " + place;
    return "Yes, there is " + (count == "1" ? "a " + what : count + " " + what) + " " + place;
  }
  if (info == "contents") {
    std::vector<std::string> names;
    for (const auto& result : results) {
      if (result.key == "name" && !result.value.empty()) names.push_back(result.value);
    }
    const auto place = "on the " + seen.location;
    if (names.empty()) return "I see nothing " + place;
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const bool vowel = std::string_view("aeiouAEIOU").find(names[i].front()) != std::string_view::npos;
      list += (i == 0                  ? ""
               : i + 1 == names.size() ? " and "
                                       : ", ") +
              std::string(vowel ? "an " : "a ") + names[i];
    }
    return "On the " + seen.location + " I see " + list;
  }
  auto count = first_of(results, {"count", "number"});
  if (count.empty()) count = "no";
  std::string what = persons
                         ? (identifies(seen.person) ? describe_person(seen.person) : std::string("person"))
                         : (seen.category.empty() ? std::string("object") : seen.category);
  if (what.rfind("the ", 0) == 0) what = what.substr(4);
  auto place = persons ? "in the " + seen.location
                       : (seen.location.empty() ? std::string("here") : "on the " + seen.location);
  return "There " + std::string(count == "1" ? "is " : "are ") + count + " " + what +
         (count == "1" ? "" : "s") + " " + place;
}

// Which object has the property asked for ("the biggest drink on the shelf").
std::string tell_described(const Observed& observed) {
  const auto& seen = observed.seen;
  auto where = seen.location.empty() ? std::string("here") : "on the " + seen.location;
  auto object = first_of(observed.results, {"object", "object_name", "answer", "description"});
  auto property = tasks::parameter_or(seen.parameters, "property");
  const std::string kind = seen.category.empty() ? std::string("object") : seen.category;
  if (object.empty()) return "I could not tell which is the " + property + " " + kind;
  return "The " + property + " " + kind + " " + where + " is the " + object;
}

// The "count" a count task reported, or nothing when it reported none or no whole number.
std::optional<long> counted(const std::vector<tasks::Parameter>& results) {
  for (const auto& result : results) {
    if (result.key != "count") continue;
    char* end = nullptr;
    const long value = std::strtol(result.value.c_str(), &end, 10);
    if (result.value.empty() || *end != '\0') return std::nullopt;
    return value;
  }
  return std::nullopt;
}

// Two counts of the same place as one: every entity either saw, by id (a count names objects in
// the order of their ids), and their number.
std::vector<tasks::Parameter> merged_counts(const std::vector<tasks::Parameter>& first,
                                            const std::vector<tasks::Parameter>& second) {
  auto entities = [](const std::vector<tasks::Parameter>& results) {
    std::vector<std::pair<std::string, std::string>> seen;  // id, name (empty for a person)
    std::vector<std::string> names;
    for (const auto& result : results) {
      if (result.key == "id") seen.emplace_back(result.value, "");
      if (result.key == "name") names.push_back(result.value);
    }
    for (std::size_t i = 0; i < names.size() && i < seen.size(); ++i) seen[i].second = names[i];
    return seen;
  };
  auto count_of = [](const std::vector<tasks::Parameter>& results) { return counted(results).value_or(0); };
  auto all = entities(first);
  auto more = entities(second);
  if ((all.empty() && count_of(first) > 0) || (more.empty() && count_of(second) > 0)) {
    // A skill that does not name what it counted: the look that saw more.
    return count_of(second) > count_of(first) ? second : first;
  }
  for (auto& entity : more) {
    if (std::none_of(all.begin(), all.end(), [&](const auto& known) { return known.first == entity.first; }))
      all.push_back(std::move(entity));
  }
  std::vector<tasks::Parameter> merged{{"count", std::to_string(all.size())}};
  for (const auto& entity : all) merged.push_back({"id", entity.first});
  for (const auto& entity : all)
    if (!entity.second.empty()) merged.push_back({"name", entity.second});
  return merged;
}

// plan_observation ends with the report to the operator.
bool tells_the_operator(const language::Frame&) { return true; }

}  // namespace

TaskRules count_rules() {
  return {.type = count_type,
          .plan = plan_observation,
          .describe_frame = count_frame,
          .describe = count_step,
          .tells_the_operator = tells_the_operator,
          .observes = true,
          .how_many = counted,
          .with_second_look = merged_counts,
          .tell = tell_count};
}
TaskRules describe_rules() {
  return {.type = "describe",
          .plan = plan_observation,
          .describe_frame = describe_frame_words,
          .describe = describe_step_words,
          .tells_the_operator = tells_the_operator,
          .observes = true,
          .tell = tell_described};
}

}  // namespace rules

}  // namespace errand::planner
