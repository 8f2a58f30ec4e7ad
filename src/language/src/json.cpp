#include "errand/language/json.hpp"

#include <sstream>

#include "errand/common/text.hpp"

namespace errand::language {

nlohmann::ordered_json to_json(const ParseResult& result) {
  nlohmann::ordered_json out;
  out["text"] = result.text;
  out["ok"] = result.ok;
  auto& steps = out["steps"] = nlohmann::ordered_json::array();
  for (const auto& step : result.steps) steps.push_back(to_json(step));
  if (!result.error.empty()) out["error"] = result.error;
  if (!result.question.empty()) out["question"] = result.question;
  if (!result.unknown_words.empty()) out["unknown_words"] = result.unknown_words;
  if (!result.unknown_names.empty()) out["unknown_names"] = result.unknown_names;
  if (!result.unused_verbs.empty()) out["unused_verbs"] = result.unused_verbs;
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
  if (frame.quantity == Frame::all) out << " quantity=all";
  else if (frame.quantity >= 2) out << " quantity=" << frame.quantity;
  field("pick", frame.pick);
  field("except", frame.except);
  if (frame.person) out << " person=" << person(*frame.person);
  if (frame.wait_for) out << " for=" << person(*frame.wait_for);
  if (frame.seconds > 0) out << " seconds=" << frame.seconds;
  field("what", frame.what);
  field("property", frame.property);
  field("info", frame.info);
  if (frame.about) out << " about=" << person(*frame.about);
  else if (frame.about_thing) out << " about=" << to_json(*frame.about_thing).dump();
  field("kind", frame.kind);
  field("topic", frame.topic);
  if (!frame.text.empty()) out << " text=\"" << frame.text << '"';
  field("at", frame.at);
  field("from", frame.from);
  field("on", frame.on);
  if (frame.to_person) out << " to=" << person(*frame.to_person);
  else field("to", frame.to);
  if (frame.condition) out << " condition";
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
