#include "errand/planner/frame_json.hpp"

#include <stdexcept>
#include <string>

namespace errand::planner {

namespace {

std::string text_field(const nlohmann::json& json, const char* key) {
  auto found = json.find(key);
  if (found == json.end() || found->is_null()) return {};
  if (!found->is_string()) throw std::invalid_argument(std::string("field '") + key + "' must be a string");
  return found->get<std::string>();
}

language::PersonRef person_from_json(const nlohmann::json& json, const char* key) {
  language::PersonRef person;
  if (json.is_string()) {
    if (json.get<std::string>() != "me") {
      throw std::invalid_argument(std::string("field '") + key + "' must be a person object or \"me\"");
    }
    person.me = true;
    return person;
  }
  if (!json.is_object()) throw std::invalid_argument(std::string("field '") + key + "' must be a person object or \"me\"");
  person.name = text_field(json, "name");
  person.gesture = text_field(json, "gesture");
  person.pose = text_field(json, "pose");
  person.at = text_field(json, "at");
  if (auto clothing = json.find("clothing"); clothing != json.end() && !clothing->is_null()) {
    if (!clothing->is_object()) throw std::invalid_argument("field 'clothing' must be an object");
    person.clothing = language::Clothing{text_field(*clothing, "color"), text_field(*clothing, "garment")};
  }
  if (json.value("me", false)) person.me = true;
  return person;
}

}  // namespace

language::Frame frame_from_json(const nlohmann::json& json) {
  if (!json.is_object()) throw std::invalid_argument("a frame must be a JSON object");
  language::Frame frame;
  frame.task = text_field(json, "task");
  if (frame.task.empty()) throw std::invalid_argument("a frame needs a 'task'");
  frame.object = text_field(json, "object");
  frame.category = text_field(json, "category");
  if (auto person = json.find("person"); person != json.end() && !person->is_null()) frame.person = person_from_json(*person, "person");
  if (auto about = json.find("about"); about != json.end() && !about->is_null()) frame.about = person_from_json(*about, "about");
  frame.at = text_field(json, "at");
  frame.from = text_field(json, "from");
  frame.on = text_field(json, "on");
  // "to" is a PLACE (a string) or a PERSON (an object, or "me" for deliver/talk/tell_info).
  if (auto to = json.find("to"); to != json.end() && !to->is_null()) {
    bool person_task = frame.task == "deliver" || frame.task == "talk" || frame.task == "tell_info";
    if (to->is_object() || (to->is_string() && to->get<std::string>() == "me" && person_task)) {
      frame.to_person = person_from_json(*to, "to");
    } else if (to->is_string()) {
      frame.to = to->get<std::string>();
    } else {
      throw std::invalid_argument("field 'to' must be a place or a person");
    }
  }
  if (auto to_person = json.find("to_person"); to_person != json.end() && !to_person->is_null()) {
    frame.to_person = person_from_json(*to_person, "to_person");
  }
  frame.topic = text_field(json, "topic");
  frame.text = text_field(json, "text");
  frame.kind = text_field(json, "kind");
  frame.what = text_field(json, "what");
  frame.property = text_field(json, "property");
  frame.info = text_field(json, "info");
  if (auto otherwise = json.find("otherwise"); otherwise != json.end() && !otherwise->is_null()) {
    frame.otherwise = frames_from_json(*otherwise);
  }
  return frame;
}

std::vector<language::Frame> frames_from_json(const nlohmann::json& json) {
  if (!json.is_array()) throw std::invalid_argument("frames must be a JSON array");
  std::vector<language::Frame> frames;
  frames.reserve(json.size());
  for (const auto& item : json) frames.push_back(frame_from_json(item));
  return frames;
}

}  // namespace errand::planner
