// Plans, steps and people in words a person understands, for the plan printout and the report.

#include <algorithm>

#include "errand/common/text.hpp"
#include "errand/planner/plan.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

std::string readable(std::string_view text) {
  std::string out(text);
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

std::string place_words(const std::string& place) { return place.empty() ? std::string("here") : "at the " + place; }

std::string first_of(const std::vector<tasks::Parameter>& results, std::initializer_list<std::string_view> keys) {
  for (auto key : keys) {
    if (const auto* value = tasks::find_parameter(results, key); value != nullptr && !value->empty()) return *value;
  }
  return {};
}

bool identifies(const tasks::PersonDescription& p) {
  return p.me || !p.name.empty() || !p.gesture.empty() || !p.pose.empty() || !p.clothing_garment.empty();
}

std::string with_article(const std::string& thing) { return thing.empty() ? std::string("something") : "the " + thing; }

namespace {
std::string the(const std::string& thing) { return "the " + thing; }
}  // namespace

std::string thing_of(const std::string& object, const std::string& category) {
  if (!object.empty()) return the(readable(object));  // an id ("rubiks_cube") reads as its words
  if (!category.empty()) return "a " + category;
  return "an object";
}

std::string place_phrase(const std::string& preposition, const std::string& place) {
  if (place.empty()) return "";
  if (same_name(place, "me")) return " " + preposition + " me";
  return " " + preposition + " the " + place;
}

bool same_person(const tasks::PersonDescription& a, const tasks::PersonDescription& b) {
  if (a.me || b.me) return a.me == b.me;
  auto agree = [](const std::string& x, const std::string& y) { return x.empty() || y.empty() || same_name(x, y); };
  auto identifies = [](const tasks::PersonDescription& p) {
    return !p.name.empty() || !p.gesture.empty() || !p.pose.empty() || !p.clothing_garment.empty();
  };
  if (!identifies(a) || !identifies(b)) return false;
  if (!(agree(a.name, b.name) && agree(a.gesture, b.gesture) && agree(a.pose, b.pose) &&
        agree(a.clothing_color, b.clothing_color) && agree(a.clothing_garment, b.clothing_garment)))
    return false;
  // And they must say one thing alike: "Jules" and "the person pointing right" contradict each
  // other nowhere, but nothing says they are one person (the robot would hand Jules's drink to
  // whoever pointed).
  auto both_say = [](const std::string& x, const std::string& y) { return !x.empty() && !y.empty(); };
  return both_say(a.name, b.name) || both_say(a.gesture, b.gesture) || both_say(a.pose, b.pose) ||
         both_say(a.clothing_garment, b.clothing_garment);
}

std::string person_in_frame(const std::optional<language::PersonRef>& ref) {
  if (!ref) return std::string("someone");
  auto description = describe_person(to_person_description(*ref));
  if (!ref->at.empty() && !ref->me) description += " at the " + ref->at;
  return description;
}

std::string describe_person(const tasks::PersonDescription& person) {
  if (person.me) return "you";
  if (!person.name.empty()) {
    std::string name = person.name;
    name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    return name;
  }
  std::string text = "the";
  if (!person.pose.empty()) text += " " + readable(person.pose);
  if (!person.gesture.empty() && person.gesture != "waving") text += " person " + readable(person.gesture);
  else if (!person.gesture.empty()) text += " waving person";
  else text += " person";
  if (!person.clothing_garment.empty()) {
    text += " wearing a";
    if (!person.clothing_color.empty()) text += " " + person.clothing_color;
    text += " " + person.clothing_garment;
  }
  return text;
}

std::string describe_step(const tasks::TaskInfo& info) {
  if (const auto& rules = rules_of(info.type); rules.describe != nullptr) return rules.describe(info);
  return readable(info.type) + (info.location.empty() ? std::string() : place_phrase("at", info.location));
}

std::string describe_frame(const language::Frame& frame) {
  if (const auto& rules = rules_of(frame.task); rules.describe_frame != nullptr) return rules.describe_frame(frame);
  return readable(frame.task) + place_phrase("at", frame.at);
}

}  // namespace errand::planner
