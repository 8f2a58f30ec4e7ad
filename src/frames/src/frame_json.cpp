#include <algorithm>
#include <stdexcept>
#include <string>

#include "errand/frames/json.hpp"

namespace errand::frames {

// ---- frames to JSON ----

nlohmann::ordered_json to_json(const PersonRef& person) {
  if (person.me) return "me";
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (!person.name.empty()) out["name"] = person.name;
  if (!person.gesture.empty()) out["gesture"] = person.gesture;
  if (!person.pose.empty()) out["pose"] = person.pose;
  if (person.clothing) {
    nlohmann::ordered_json clothing = nlohmann::ordered_json::object();
    if (!person.clothing->color.empty()) clothing["color"] = person.clothing->color;
    if (!person.clothing->garment.empty()) clothing["garment"] = person.clothing->garment;
    out["clothing"] = clothing;
  }
  if (!person.at.empty()) out["at"] = person.at;
  return out;
}

nlohmann::ordered_json to_json(const ThingRef& thing) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (!thing.object.empty()) out["object"] = thing.object;
  if (!thing.category.empty()) out["category"] = thing.category;
  if (!thing.at.empty()) out["at"] = thing.at;
  return out;
}

nlohmann::ordered_json to_json(const Frame& frame) {
  nlohmann::ordered_json out;
  out["task"] = frame.task;
  auto text = [&](const char* key, const std::string& value) {
    if (!value.empty()) out[key] = value;
  };
  text("object", frame.object);
  text("category", frame.category);
  if (frame.quantity == Frame::all)
    out["quantity"] = "all";
  else if (frame.quantity >= 2)
    out["quantity"] = frame.quantity;
  text("pick", frame.pick);
  text("except", frame.except);
  if (frame.person) out["person"] = to_json(*frame.person);
  if (frame.wait_for) out["for"] = to_json(*frame.wait_for);
  if (frame.seconds > 0) out["seconds"] = frame.seconds;
  text("what", frame.what);
  text("property", frame.property);
  text("info", frame.info);
  if (frame.about)
    out["about"] = to_json(*frame.about);
  else if (frame.about_thing)
    out["about"] = to_json(*frame.about_thing);
  text("kind", frame.kind);
  text("topic", frame.topic);
  text("text", frame.text);
  text("at", frame.at);
  text("from", frame.from);
  text("on", frame.on);
  if (frame.to_person)
    out["to"] = to_json(*frame.to_person);
  else
    text("to", frame.to);
  if (frame.condition) out["condition"] = true;
  if (!frame.otherwise.empty()) {
    auto& steps = out["otherwise"] = nlohmann::ordered_json::array();
    for (const auto& step : frame.otherwise) steps.push_back(to_json(step));
  }
  return out;
}

// ---- JSON to frames ----

namespace {

// "otherwise" nests frames; a plan is never this deep, and a bound keeps a hostile file from
// exhausting the stack.
constexpr int max_depth = 16;

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

const nlohmann::json* field(const nlohmann::json& json, const char* key) {
  auto found = json.find(key);
  if (found == json.end() || found->is_null()) return nullptr;
  return &*found;
}

std::string text_field(const nlohmann::json& json, const char* key) {
  const auto* found = field(json, key);
  if (found == nullptr) return {};
  if (!found->is_string()) bad(std::string("field '") + key + "' must be a string");
  return found->get<std::string>();
}

PersonRef person_from_json(const nlohmann::json& json, const char* key) {
  PersonRef person;
  if (json.is_string()) {
    if (json.get<std::string>() != "me")
      bad(std::string("field '") + key + "' must be a person object or \"me\"");
    person.me = true;
    return person;
  }
  if (!json.is_object()) bad(std::string("field '") + key + "' must be a person object or \"me\"");
  person.name = text_field(json, "name");
  person.gesture = text_field(json, "gesture");
  person.pose = text_field(json, "pose");
  person.at = text_field(json, "at");
  if (const auto* clothing = field(json, "clothing")) {
    if (!clothing->is_object()) bad("field 'clothing' must be an object");
    person.clothing = Clothing{text_field(*clothing, "color"), text_field(*clothing, "garment")};
  }
  if (const auto* me = field(json, "me")) {
    if (!me->is_boolean()) bad("field 'me' must be true or false");
    if (me->get<bool>()) {  // the operator: nothing else to say
      PersonRef operator_ref;
      operator_ref.me = true;
      return operator_ref;
    }
  }
  return person;
}

// A whole number from a JSON number; rejects fractions and values outside [low, high].
int whole_number(const nlohmann::json& json, const char* key, long long low, long long high) {
  if (!json.is_number()) bad(std::string("field '") + key + "' must be a number");
  if (json.is_number_float()) {
    double value = json.get<double>();
    if (!(value >= static_cast<double>(low) && value <= static_cast<double>(high)) ||
        value != static_cast<double>(static_cast<long long>(value)))
      bad(std::string("field '") + key + "' must be a whole number from " + std::to_string(low) + " to " +
          std::to_string(high));
    return static_cast<int>(value);
  }
  bool outside =
      json.is_number_unsigned()
          ? json.get<unsigned long long>() > static_cast<unsigned long long>(high) ||
                json.get<unsigned long long>() < static_cast<unsigned long long>(std::max(low, 0LL))
          : (json.get<long long>() < low || json.get<long long>() > high);
  if (outside)
    bad(std::string("field '") + key + "' must be a whole number from " + std::to_string(low) + " to " +
        std::to_string(high));
  return static_cast<int>(json.get<long long>());
}

// A day is the longest wait anyone asks a home robot for; a thousand things the most it handles.
constexpr long long max_seconds = 24 * 3600;
constexpr long long max_quantity = 1000;

std::vector<Frame> frames_at_depth(const nlohmann::json& json, int depth);

Frame frame_at_depth(const nlohmann::json& json, int depth) {
  if (!json.is_object()) bad("a frame must be a JSON object");
  Frame frame;
  frame.task = text_field(json, "task");
  if (frame.task.empty()) bad("a frame needs a 'task'");
  frame.object = text_field(json, "object");
  frame.category = text_field(json, "category");
  if (const auto* person = field(json, "person")) frame.person = person_from_json(*person, "person");
  frame.info = text_field(json, "info");
  if (const auto* about = field(json, "about")) {
    // About a thing when it names one, or a place's contents; otherwise about a person.
    bool thing = about->is_object() && (field(*about, "object") != nullptr ||
                                        field(*about, "category") != nullptr || frame.info == "contents");
    if (thing)
      frame.about_thing =
          ThingRef{text_field(*about, "object"), text_field(*about, "category"), text_field(*about, "at")};
    else
      frame.about = person_from_json(*about, "about");
  }
  frame.at = text_field(json, "at");
  frame.from = text_field(json, "from");
  frame.on = text_field(json, "on");
  // "to" is a PLACE (a string) or a PERSON (an object, or "me" for deliver/talk/tell_info).
  if (const auto* to = field(json, "to")) {
    bool person_task = frame.task == "deliver" || frame.task == "talk" || frame.task == "tell_info";
    if (to->is_object() || (to->is_string() && to->get<std::string>() == "me" && person_task)) {
      frame.to_person = person_from_json(*to, "to");
    } else if (to->is_string()) {
      frame.to = to->get<std::string>();
    } else {
      bad("field 'to' must be a place or a person");
    }
  }
  if (const auto* to_person = field(json, "to_person"))
    frame.to_person = person_from_json(*to_person, "to_person");
  if (frame.to_person) frame.to.clear();  // one "to": a person when one is given
  frame.topic = text_field(json, "topic");
  frame.text = text_field(json, "text");
  frame.kind = text_field(json, "kind");
  frame.what = text_field(json, "what");
  frame.property = text_field(json, "property");
  if (const auto* quantity = field(json, "quantity")) {
    if (quantity->is_string()) {
      if (quantity->get<std::string>() != "all") bad("field 'quantity' must be a number >= 2 or \"all\"");
      frame.quantity = Frame::all;
    } else {
      frame.quantity = whole_number(*quantity, "quantity", 2, max_quantity);
    }
  }
  frame.pick = text_field(json, "pick");
  frame.except = text_field(json, "except");
  if (const auto* wait_for = field(json, "for")) frame.wait_for = person_from_json(*wait_for, "for");
  if (const auto* seconds = field(json, "seconds"))
    frame.seconds = whole_number(*seconds, "seconds", 1, max_seconds);
  if (const auto* condition = field(json, "condition")) {
    if (!condition->is_boolean()) bad("field 'condition' must be true or false");
    frame.condition = condition->get<bool>();
  }
  if (const auto* otherwise = field(json, "otherwise")) {
    if (depth >= max_depth) bad("'otherwise' nested more than " + std::to_string(max_depth) + " deep");
    frame.otherwise = frames_at_depth(*otherwise, depth + 1);
  }
  return frame;
}

std::vector<Frame> frames_at_depth(const nlohmann::json& json, int depth) {
  if (!json.is_array()) bad("frames must be a JSON array");
  std::vector<Frame> frames;
  frames.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    try {
      frames.push_back(frame_at_depth(json[i], depth));
    } catch (const std::invalid_argument& error) {
      if (depth > 0) throw;  // the outermost list names the step
      bad("step " + std::to_string(i + 1) + ": " + error.what());
    }
  }
  return frames;
}

}  // namespace

Frame frame_from_json(const nlohmann::json& json) { return frame_at_depth(json, 0); }

std::vector<Frame> frames_from_json(const nlohmann::json& json) { return frames_at_depth(json, 0); }

}  // namespace errand::frames
