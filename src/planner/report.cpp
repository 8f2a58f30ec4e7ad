#include "errand/planner/report.hpp"

#include <nlohmann/json.hpp>

namespace errand::planner {

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::not_started: return "not_started";
    case Outcome::done: return "done";
    case Outcome::done_otherwise: return "done_otherwise";
    case Outcome::ended: return "ended";
    case Outcome::skipped: return "skipped";
    case Outcome::failed: return "failed";
    case Outcome::stopped: return "stopped";
  }
  return "not_started";
}

bool counts_as_done(Outcome outcome) {
  return outcome == Outcome::done || outcome == Outcome::done_otherwise || outcome == Outcome::ended;
}

std::string Report::to_text() const {
  std::string text;
  if (refused) {
    text = "I cannot do this command:";
    for (const auto& refusal : refusals) text += "\n  - " + refusal;
    return text;
  }
  std::size_t done = 0;
  for (const auto& frame : frames) done += counts_as_done(frame.outcome) ? 1 : 0;
  if (frames.empty()) text = "There was nothing to do.";
  else if (carried_out) text = "I did everything you asked.";
  else if (stopped) text = "I stopped as you told me, after " + std::to_string(done) + " of " + std::to_string(frames.size()) + " things.";
  else text = "I did " + std::to_string(done) + " of the " + std::to_string(frames.size()) + " things you asked.";
  for (const auto& frame : frames) {
    text += "\n  - " + frame.said + ": ";
    switch (frame.outcome) {
      case Outcome::done: text += "done"; break;
      case Outcome::done_otherwise: text += "done another way (" + frame.message + ")"; break;
      case Outcome::ended: text += "done until you told me to continue"; break;
      case Outcome::skipped: text += "skipped: " + frame.message; break;
      case Outcome::failed: text += "failed: " + frame.message; break;
      case Outcome::stopped: text += "stopped"; break;
      case Outcome::not_started: text += "not started"; break;
    }
  }
  return text;
}

namespace {

nlohmann::json person_json(const tasks::PersonDescription& person) {
  nlohmann::json json = nlohmann::json::object();
  if (person.me) json["me"] = true;
  if (!person.name.empty()) json["name"] = person.name;
  if (!person.gesture.empty()) json["gesture"] = person.gesture;
  if (!person.pose.empty()) json["pose"] = person.pose;
  if (!person.clothing_color.empty()) json["clothing_color"] = person.clothing_color;
  if (!person.clothing_garment.empty()) json["clothing_garment"] = person.clothing_garment;
  if (!person.at.empty()) json["at"] = person.at;
  return json;
}

nlohmann::json info_json(const tasks::TaskInfo& info) {
  nlohmann::json json;
  json["type"] = info.type;
  if (!info.location.empty()) json["location"] = info.location;
  if (!info.object.empty()) json["object"] = info.object;
  if (!info.category.empty()) json["category"] = info.category;
  if (!info.person.empty()) json["person"] = person_json(info.person);
  if (!info.text.empty()) json["text"] = info.text;
  for (const auto& parameter : info.parameters) json["parameters"][parameter.key] = parameter.value;
  return json;
}

}  // namespace

std::string Report::to_json() const {
  nlohmann::json json;
  json["carried_out"] = carried_out;
  json["stopped"] = stopped;
  json["refused"] = refused;
  json["refusals"] = refusals;
  json["summary"] = to_text();
  json["started"] = started;
  json["ended"] = ended;
  json["frames"] = nlohmann::json::array();
  for (const auto& frame : frames) {
    json["frames"].push_back({{"task", frame.task}, {"said", frame.said}, {"outcome", to_string(frame.outcome)},
                              {"reason", frame.reason}, {"message", frame.message}});
  }
  json["steps"] = nlohmann::json::array();
  for (const auto& step : steps) {
    nlohmann::json entry{{"id", step.id}, {"frame", step.frame}, {"origin", step.origin}, {"task", info_json(step.info)},
                         {"outcome", to_string(step.outcome)}, {"reason", step.reason}, {"message", step.message},
                         {"attempts", step.attempts}, {"started", step.started}, {"ended", step.ended}};
    for (const auto& result : step.results) entry["results"].push_back({{"key", result.key}, {"value", result.value}});
    json["steps"].push_back(std::move(entry));
  }
  return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace errand::planner
