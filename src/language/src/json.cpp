#include "errand/language/json.hpp"

#include <sstream>

#include "errand/common/text.hpp"

namespace errand::language {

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

nlohmann::ordered_json to_json(const Frame& frame) {
  nlohmann::ordered_json out;
  out["task"] = frame.task;
  auto text = [&](const char* key, const std::string& value) {
    if (!value.empty()) out[key] = value;
  };
  text("object", frame.object);
  text("category", frame.category);
  if (frame.person) out["person"] = to_json(*frame.person);
  text("what", frame.what);
  text("property", frame.property);
  text("info", frame.info);
  if (frame.about) out["about"] = to_json(*frame.about);
  text("kind", frame.kind);
  text("topic", frame.topic);
  text("text", frame.text);
  text("at", frame.at);
  text("from", frame.from);
  text("on", frame.on);
  if (frame.to_person) out["to"] = to_json(*frame.to_person);
  else text("to", frame.to);
  if (!frame.otherwise.empty()) {
    auto& steps = out["otherwise"] = nlohmann::ordered_json::array();
    for (const auto& step : frame.otherwise) steps.push_back(to_json(step));
  }
  return out;
}

nlohmann::ordered_json to_json(const ParseResult& result) {
  nlohmann::ordered_json out;
  out["text"] = result.text;
  out["ok"] = result.ok;
  auto& steps = out["steps"] = nlohmann::ordered_json::array();
  for (const auto& step : result.steps) steps.push_back(to_json(step));
  if (!result.error.empty()) out["error"] = result.error;
  if (!result.question.empty()) out["question"] = result.question;
  if (!result.unknown_words.empty()) out["unknown_words"] = result.unknown_words;
  if (!result.corrections.empty()) {
    auto& corrections = out["corrections"] = nlohmann::ordered_json::array();
    for (const auto& correction : result.corrections)
      corrections.push_back({{"heard", correction.heard}, {"taken_for", correction.taken_for},
                             {"confidence", correction.confidence}});
  }
  if (result.confidence < 1.0) out["confidence"] = result.confidence;
  return out;
}

namespace {

bool matches(const nlohmann::json& expected, const nlohmann::json& got, const std::string& where, std::string* why) {
  auto differ = [&](const std::string& reason) {
    if (why != nullptr) *why = where + reason;
    return false;
  };
  if (expected.is_object()) {
    if (!got.is_object()) return differ("expected " + expected.dump() + ", got " + got.dump());
    for (const auto& [key, value] : expected.items()) {
      auto it = got.find(key);
      if (it == got.end()) return differ("missing '" + key + "' (expected " + value.dump() + ")");
      if (!matches(value, *it, where + key + ".", why)) return false;
    }
    return true;
  }
  if (expected.is_array()) {
    if (!got.is_array()) return differ("expected a list, got " + got.dump());
    if (expected.size() != got.size())
      return differ("expected " + std::to_string(expected.size()) + " items, got " + std::to_string(got.size()));
    for (std::size_t i = 0; i < expected.size(); ++i)
      if (!matches(expected[i], got[i], where + "[" + std::to_string(i + 1) + "].", why)) return false;
    return true;
  }
  if (expected.is_string()) {
    if (!got.is_string() || !same_name(expected.get<std::string>(), got.get<std::string>()))
      return differ("expected " + expected.dump() + ", got " + got.dump());
    return true;
  }
  if (expected != got) return differ("expected " + expected.dump() + ", got " + got.dump());
  return true;
}

}  // namespace

bool json_matches(const nlohmann::json& expected, const nlohmann::json& got, std::string* why) {
  return matches(expected, got, "", why);
}

namespace {

void describe_frame(std::ostringstream& out, const Frame& frame, int depth) {
  auto person = [](const PersonRef& ref) { return to_json(ref).dump(); };
  out << frame.task;
  auto field = [&](const char* key, const std::string& value) {
    if (!value.empty()) out << ' ' << key << '=' << value;
  };
  field("object", frame.object);
  field("category", frame.category);
  if (frame.person) out << " person=" << person(*frame.person);
  field("what", frame.what);
  field("property", frame.property);
  field("info", frame.info);
  if (frame.about) out << " about=" << person(*frame.about);
  field("kind", frame.kind);
  field("topic", frame.topic);
  if (!frame.text.empty()) out << " text=\"" << frame.text << '"';
  field("at", frame.at);
  field("from", frame.from);
  field("on", frame.on);
  if (frame.to_person) out << " to=" << person(*frame.to_person);
  else field("to", frame.to);
  out << '\n';
  for (std::size_t i = 0; i < frame.otherwise.size(); ++i) {
    out << std::string(static_cast<std::size_t>(depth + 1) * 3, ' ') << "otherwise " << i + 1 << ". ";
    describe_frame(out, frame.otherwise[i], depth + 1);
  }
}

}  // namespace

std::string to_text(const ParseResult& result) {
  std::ostringstream out;
  for (std::size_t i = 0; i < result.steps.size(); ++i) {
    out << i + 1 << ". ";
    describe_frame(out, result.steps[i], 0);
  }
  for (const auto& correction : result.corrections)
    out << "heard '" << correction.heard << "' as '" << correction.taken_for << "' (confidence "
        << static_cast<int>(correction.confidence * 100) << "%)\n";
  if (!result.ok) {
    out << "not understood: " << result.error << '\n';
    if (!result.question.empty()) out << "question: " << result.question << '\n';
  }
  return out.str();
}

}  // namespace errand::language
