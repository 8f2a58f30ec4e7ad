#include "errand/referee/mutate.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "errand/common/text.hpp"

namespace errand::referee {
namespace {

using language::Frame;

// Another name of the same kind, different from `now` (compared as names are).
std::optional<std::string> other(const std::vector<std::string>& names, const std::string& now,
                                 std::mt19937_64& random) {
  std::vector<std::string> options;
  for (const auto& name : names) {
    if (!same_name(name, now)) options.push_back(name);
  }
  if (options.empty()) return std::nullopt;
  return options[random() % options.size()];
}

struct Vocabulary {
  std::vector<std::string> objects, categories, people, rooms, locations, placeable;
};

Vocabulary vocabulary_of(const world::World& world) {
  Vocabulary words;
  std::set<std::string> objects, categories, people;
  for (const auto& object : world.semantic().objects) {
    objects.insert(normalize_name(object.name));
    categories.insert(normalize_name(object.category));
  }
  for (const auto& person : world.semantic().people) {
    if (person.id != "operator" && !person.name.empty()) people.insert(person.name);
  }
  words.objects.assign(objects.begin(), objects.end());
  words.categories.assign(categories.begin(), categories.end());
  words.people.assign(people.begin(), people.end());
  for (const auto& room : world.semantic().rooms) words.rooms.push_back(room.name);
  for (const auto& location : world.semantic().locations) {
    words.locations.push_back(location.name);
    if (location.placeable) words.placeable.push_back(location.name);
  }
  return words;
}

// Places of the kind `now` names: rooms for a room, locations for a location.
const std::vector<std::string>& places_like(const Vocabulary& words, const world::World& world,
                                            const std::string& now, bool placeable) {
  auto ref = world.find(now);
  if (ref && ref->kind == world::EntityKind::room) return words.rooms;
  return placeable ? words.placeable : words.locations;
}

// Every way one slot of the frame can be changed.
// `frame` is one of `all`: a change is made there, copied, and undone.
void changes_of(Frame& frame, const Vocabulary& words, const world::World& world, std::mt19937_64& random,
                std::vector<std::function<std::optional<Mutation>()>>& out, std::vector<Frame>& all) {
  auto change = [&](std::string* field, const std::vector<std::string>* names, const char* slot) {
    if (field->empty() || same_name(*field, "me") || names->empty()) return;
    out.push_back([field, names, slot, &random, &all]() -> std::optional<Mutation> {
      auto to = other(*names, *field, random);
      if (!to) return std::nullopt;
      const std::string from = *field;
      *field = *to;
      Mutation mutation{all, slot, from, *to};
      *field = from;
      // The same value elsewhere in the command ("take the coke ... bring it") changes with it.
      auto replace = [&](std::string& value) {
        if (same_name(value, from)) value = *to;
      };
      for (auto& step : mutation.frames) {
        for (auto* value : {&step.object, &step.category, &step.at, &step.from, &step.to, &step.on})
          replace(*value);
        for (auto* person : {&step.person, &step.to_person, &step.about}) {
          if (*person) {
            replace((*person)->name);
            replace((*person)->at);
          }
        }
      }
      return mutation;
    });
  };
  change(&frame.object, &words.objects, "object");
  change(&frame.category, &words.categories, "category");
  for (auto* place : {&frame.at, &frame.from, &frame.to}) {
    if (!place->empty()) change(place, &places_like(words, world, *place, false), "place");
  }
  if (!frame.on.empty()) change(&frame.on, &places_like(words, world, frame.on, true), "place");
  for (auto* person : {&frame.person, &frame.to_person, &frame.about}) {
    if (*person && !(*person)->name.empty()) change(&(*person)->name, &words.people, "person");
  }
  static const std::vector<std::string> infos{"name", "pose", "gesture"};
  // The slots of a frame are its type's (command-frames.md): only tell_info says an info, only
  // talk a topic.
  change(&frame.info, &infos, "info");
  static const std::vector<std::string> topics{"time",      "date_today",   "date_tomorrow",
                                               "team_name", "team_country", "weekday"};
  change(&frame.topic, &topics, "info");
}

}  // namespace

std::optional<Mutation> mutate_one_slot(const std::vector<Frame>& frames, const world::World& world,
                                        std::mt19937_64& random) {
  const Vocabulary words = vocabulary_of(world);
  std::vector<Frame> copy = frames;
  std::vector<std::function<std::optional<Mutation>()>> changes;
  for (auto& frame : copy) changes_of(frame, words, world, random, changes, copy);
  std::shuffle(changes.begin(), changes.end(), random);
  for (auto& change : changes) {
    if (auto mutation = change()) return mutation;
  }
  return std::nullopt;
}

}  // namespace errand::referee
