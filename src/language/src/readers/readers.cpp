// The readers errand's parser knows: one line per file of this folder. A verb class of the
// language file must have a reader here (load_language_file refuses one that has none).
#include <map>

#include "reader.hpp"

namespace errand::language::reading {

Reading answer_reading();
Reading fetch_reading();
Reading find_reading();
Reading follow_reading();
Reading greet_reading();
Reading guide_reading();
Reading hear_reading();
Reading interruption_reading();
Reading navigate_reading();
Reading observation_reading();
Reading place_reading();
Reading talk_reading();
Reading tell_info_reading();
Reading wait_reading();

const std::vector<Reading>& readings() {
  static const std::vector<Reading> all{
      answer_reading(), fetch_reading(), find_reading(),         follow_reading(),   greet_reading(),
      guide_reading(),  hear_reading(),  interruption_reading(), navigate_reading(), observation_reading(),
      place_reading(),  talk_reading(),  tell_info_reading(),    wait_reading(),
  };
  return all;
}

namespace {

template <typename Declaration>
std::map<std::string, const Declaration*, std::less<>> index(std::vector<Declaration> Reading::*list) {
  std::map<std::string, const Declaration*, std::less<>> by_name;
  for (const auto& reading : readings())
    for (const auto& declaration : reading.*list) {
      if constexpr (std::is_same_v<Declaration, VerbClass>)
        by_name.emplace(declaration.name, &declaration);
      else
        by_name.emplace(declaration.type, &declaration);
    }
  return by_name;
}

}  // namespace

const VerbClass* verb_class(std::string_view name) {
  static const auto by_name = index(&Reading::verbs);
  auto found = by_name.find(name);
  return found == by_name.end() ? nullptr : found->second;
}

const FrameKind& frame_kind(std::string_view type) {
  static const auto by_type = index(&Reading::frames);
  static const FrameKind none;
  auto found = by_type.find(type);
  return found == by_type.end() ? none : *found->second;
}

bool any_class(const Clause& clause, bool VerbClass::*property) {
  return std::any_of(clause.verb_classes.begin(), clause.verb_classes.end(), [&](const std::string& name) {
    const VerbClass* verb = verb_class(name);
    return verb != nullptr && verb->*property;
  });
}

bool any_class(const Clause& clause, PlaceAfterTo place_after_to) {
  return std::any_of(clause.verb_classes.begin(), clause.verb_classes.end(), [&](const std::string& name) {
    const VerbClass* verb = verb_class(name);
    return verb != nullptr && verb->place_after_to == place_after_to;
  });
}

}  // namespace errand::language::reading

namespace errand::language {

std::vector<std::string> verb_class_names() {
  std::vector<std::string> names;
  for (const auto& reading : reading::readings())
    for (const auto& verb : reading.verbs) names.push_back(verb.name);
  return names;
}

}  // namespace errand::language
