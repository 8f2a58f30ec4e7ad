#pragma once
// describe: tells which object perception sees at `location` (default: the robot's room),
// of `category` when given, is the biggest/largest (volume), smallest, heaviest, lightest or
// thinnest (parameter "property"), from the sizes and weights of the world. Objects without
// the measure are left out. Fails with not_found when nothing measurable is seen. Results:
// object_id, object_name, property, value; the answer is said.

#include <functional>

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

class DescribeTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"property", tasks::ParameterType::text, "", "what to describe: the biggest, lightest, ... object, or a person's pose, gesture, ..."}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    property_ = normalize_name(parameter("property"));
    if (!world::is_measured_property(property_)) return fail(tasks::Reason::bad_request, "I cannot tell the '" + property_ + "' object");
    bool unknown = false;
    place_ = detail::inspected_place(body(), info.location, unknown);
    if (unknown) return fail(tasks::Reason::not_found, "there is no place called '" + info.location + "'");
    if (!body().can_inspect(place_)) {
      return fail(tasks::Reason::out_of_reach, "I cannot see the " + body().world().name_of(place_) + " from here");
    }
    busy_for(body().config().perception_time, now);
    set_info("looking for the " + property_ + " object");
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    const bool largest = world::largest_wins(property_);
    const world::Object* best = nullptr;
    double best_value = 0.0;
    for (const world::Object* object : body().look_at_objects(place_)) {
      if (!body().object_matches(*object, "", info().category)) continue;
      auto value = world::measure_for(property_, *object);
      if (!value) continue;
      if (!best || (largest ? *value > best_value : *value < best_value)) {
        best = object;
        best_value = *value;
      }
    }
    if (!best) return fail(tasks::Reason::not_found, "I see nothing I can compare here");
    set_result("object_id", best->id);
    set_result("object_name", best->name);
    set_result("property", property_);
    set_result("value", std::to_string(best_value));
    std::string sentence = "The " + property_ + " " + (info().category.empty() ? "object" : info().category);
    if (!place_.empty()) sentence += " at the " + detail::display_name(body().world(), place_);
    sentence += " is the " + best->name + ".";
    body().say(sentence);
    set_result("said", sentence);
    succeed(sentence);
  }

 private:
  std::string property_;
  std::string place_;
};

}  // namespace errand::sim
