#include "errand/sim/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <functional>

#include "errand/common/atomic_file.hpp"
#include "errand/common/yaml_location.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/common/text.hpp"
#include "errand/tasks/config_yaml.hpp"

namespace errand::sim {
namespace {

using tasks::config_yaml::refuse_deep_nesting;
using tasks::config_yaml::where;

YAML::Node parse(std::string_view text, const std::string& file) {
  refuse_deep_nesting(text, file);
  try {
    YAML::Node root = YAML::Load(std::string(text));
    if (!root.IsNull() && !root.IsMap()) throw LoadError(where(file, root), "expected a map of settings");
    return root;
  } catch (const YAML::Exception& error) {
    throw LoadError(yaml_location(file, error.mark), error.msg);
  }
}

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  double number(const YAML::Node& node, const std::string& key, double low, double high) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value) ||
        value < low || value > high) {
      throw LoadError(where(file_, node), key + " must be a number from " + format(low) + " to " + format(high));
    }
    return value;
  }
  double positive(const YAML::Node& node, const std::string& key) const {
    double value = number(node, key, 0.0, 1e9);
    if (value <= 0.0) throw LoadError(where(file_, node), key + " must be more than 0");
    return value;
  }
  double rate(const YAML::Node& node, const std::string& key) const { return number(node, key, 0.0, 1.0); }
  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) throw LoadError(where(file_, node), key + " must be text");
    return node.Scalar();
  }
  std::vector<std::string> texts(const YAML::Node& node, const std::string& key) const {
    std::vector<std::string> values;
    if (node.IsNull()) return values;
    if (!node.IsSequence()) throw LoadError(where(file_, node), key + " must be a list");
    for (const auto& item : node) values.push_back(text(item, key));
    return values;
  }
  // Calls handlers[key] for every entry; unknown keys are errors naming the known ones.
  void each(const YAML::Node& map, const std::string& what,
            const std::map<std::string, std::function<void(const YAML::Node&)>>& handlers) const {
    if (map.IsNull()) return;
    if (!map.IsMap()) throw LoadError(where(file_, map), what + " must be a map");
    for (const auto& entry : map) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
      auto handler = handlers.find(key);
      if (handler == handlers.end()) {
        std::string known;
        for (const auto& [name, unused] : handlers) known += (known.empty() ? "" : ", ") + name;
        throw LoadError(where(file_, entry.first), "unknown key '" + key + "' in " + what + " (known: " + known + ")");
      }
      handler->second(entry.second);
    }
  }

 private:
  static std::string format(double value) {
    std::string text = std::to_string(value);
    while (text.size() > 1 && text.back() == '0') text.pop_back();
    if (!text.empty() && text.back() == '.') text.pop_back();
    return text;
  }
  const std::string& file_;
};

bool valid_clock_time(const std::string& text) {
  if (text.size() != 5 || text[2] != ':') return false;
  for (int i : {0, 1, 3, 4}) {
    if (!std::isdigit(static_cast<unsigned char>(text[static_cast<std::size_t>(i)]))) return false;
  }
  return std::stoi(text.substr(0, 2)) < 24 && std::stoi(text.substr(3, 2)) < 60;
}

bool valid_date(const std::string& text) {
  if (text.size() != 10 || text[4] != '-' || text[7] != '-') return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i != 4 && i != 7 && !std::isdigit(static_cast<unsigned char>(text[i]))) return false;
  }
  int month = std::stoi(text.substr(5, 2));
  int day = std::stoi(text.substr(8, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

}  // namespace

std::string normalize_question(std::string_view question) {
  std::string letters;
  for (char c : question) {
    letters += std::isalnum(static_cast<unsigned char>(c)) || c == '\'' ? c : ' ';
  }
  return normalize_name(letters);
}

SimConfig parse_sim_config(std::string_view yaml_text, const std::string& file_name) {
  const YAML::Node root = parse(yaml_text, file_name);
  const Reader read(file_name);
  SimConfig config;
  auto positive = [&](double& target, const std::string& key) {
    return [&target, &read, key](const YAML::Node& node) { target = read.positive(node, key); };
  };
  read.each(root, "the simulator settings", {
    {"robot", [&](const YAML::Node& node) {
       read.each(node, "robot", {
         {"radius", positive(config.robot_radius, "robot.radius")},
         {"speed", positive(config.robot_speed, "robot.speed")},
         {"goal_tolerance", positive(config.goal_tolerance, "robot.goal_tolerance")},
         {"reach", positive(config.reach, "robot.reach")},
         {"approach_distance", positive(config.approach_distance, "robot.approach_distance")},
       });
     }},
    {"doors", [&](const YAML::Node& node) {
       read.each(node, "doors", {
         {"width", positive(config.door_width, "doors.width")},
         {"open_time", positive(config.door_open_time, "doors.open_time")},
         {"help_wait", positive(config.door_help_wait, "doors.help_wait")},
         {"help_time", positive(config.door_help_time, "doors.help_time")},
       });
     }},
    {"arm", [&](const YAML::Node& node) {
       read.each(node, "arm", {
         {"grasp_time", positive(config.grasp_time, "arm.grasp_time")},
         {"place_time", positive(config.place_time, "arm.place_time")},
         {"retract_time", positive(config.retract_time, "arm.retract_time")},
       });
     }},
    {"perception", [&](const YAML::Node& node) {
       read.each(node, "perception", {
         {"time", positive(config.perception_time, "perception.time")},
         {"object_sight_range", positive(config.object_sight_range, "perception.object_sight_range")},
         {"person_sight_range", positive(config.person_sight_range, "perception.person_sight_range")},
       });
     }},
    {"speech", [&](const YAML::Node& node) {
       read.each(node, "speech", {
         {"words_per_second", positive(config.words_per_second, "speech.words_per_second")},
         {"listen_time", positive(config.listen_time, "speech.listen_time")},
         {"hear_wait", positive(config.hear_wait, "speech.hear_wait")},
         {"speaking_distance", positive(config.speaking_distance, "speech.speaking_distance")},
         {"hear_script", [&](const YAML::Node& list) { config.hear_script = read.texts(list, "speech.hear_script"); }},
       });
     }},
    {"people", [&](const YAML::Node& node) {
       read.each(node, "people", {
         {"speed", positive(config.person_speed, "people.speed")},
         {"follow_distance", positive(config.follow_distance, "people.follow_distance")},
       });
     }},
    {"team", [&](const YAML::Node& node) {
       read.each(node, "team", {
         {"name", [&](const YAML::Node& v) { config.topics.team_name = read.text(v, "team.name"); }},
         {"country", [&](const YAML::Node& v) { config.topics.team_country = read.text(v, "team.country"); }},
         {"affiliation", [&](const YAML::Node& v) { config.topics.team_affiliation = read.text(v, "team.affiliation"); }},
         {"self_introduction", [&](const YAML::Node& v) {
            config.topics.self_introduction = read.text(v, "team.self_introduction"); }},
       });
     }},
    {"clock", [&](const YAML::Node& node) {
       read.each(node, "clock", {
         {"start_time", [&](const YAML::Node& v) {
            config.start_time = read.text(v, "clock.start_time");
            if (!valid_clock_time(config.start_time)) throw LoadError(where(file_name, v), "clock.start_time must be HH:MM");
          }},
         {"date", [&](const YAML::Node& v) {
            config.date = read.text(v, "clock.date");
            if (!valid_date(config.date)) throw LoadError(where(file_name, v), "clock.date must be YYYY-MM-DD");
          }},
       });
     }},
    {"answers", [&](const YAML::Node& node) {
       if (node.IsNull()) return;
       if (!node.IsSequence()) throw LoadError(where(file_name, node), "answers must be a list of {question, answer}");
       for (const auto& item : node) {
         std::string question, answer;
         read.each(item, "an answer", {
           {"question", [&](const YAML::Node& v) { question = read.text(v, "question"); }},
           {"answer", [&](const YAML::Node& v) { answer = read.text(v, "answer"); }},
         });
         if (question.empty() || answer.empty()) {
           throw LoadError(where(file_name, item), "an answer needs both question and answer");
         }
         config.answers[normalize_question(question)] = answer;
       }
     }},
  });
  return config;
}

FaultConfig parse_fault_config(std::string_view yaml_text, const std::string& file_name) {
  const YAML::Node root = parse(yaml_text, file_name);
  const Reader read(file_name);
  FaultConfig faults;
  auto rate = [&](double& target, const std::string& key) {
    return [&target, &read, key](const YAML::Node& node) { target = read.rate(node, key); };
  };
  read.each(root, "the fault settings", {
    {"unreachable_rate", rate(faults.unreachable_rate, "unreachable_rate")},
    {"unreachable_targets", [&](const YAML::Node& node) { faults.unreachable_targets = read.texts(node, "unreachable_targets"); }},
    {"grasp_failure_rate", rate(faults.grasp_failure_rate, "grasp_failure_rate")},
    {"perception_miss_rate", rate(faults.perception_miss_rate, "perception_miss_rate")},
    {"misclassification_rate", rate(faults.misclassification_rate, "misclassification_rate")},
    {"freeze_rate", rate(faults.freeze_rate, "freeze_rate")},
    {"frozen_tasks", [&](const YAML::Node& node) { faults.frozen_tasks = read.texts(node, "frozen_tasks"); }},
    {"false_detection_rate", rate(faults.false_detection_rate, "false_detection_rate")},
    {"closed_door_rate", rate(faults.closed_door_rate, "closed_door_rate")},
    {"openable_door_share", rate(faults.openable_door_share, "openable_door_share")},
    {"door_help_rate", rate(faults.door_help_rate, "door_help_rate")},
    {"person_walks_away_rate", rate(faults.person_walks_away_rate, "person_walks_away_rate")},
    {"mishear_rate", rate(faults.mishear_rate, "mishear_rate")},
  });
  return faults;
}

SimConfig load_sim_config(const std::filesystem::path& file) {
  return parse_sim_config(read_file(file), file.string());
}

FaultConfig load_fault_config(const std::filesystem::path& file) {
  return parse_fault_config(read_file(file), file.string());
}

SimConfig load_default_sim_config() { return load_sim_config(data_dir() / "config" / "sim.yaml"); }

FaultConfig load_faults(std::string_view name_or_path) {
  const std::string name(name_or_path);
  if (name.find('/') == std::string::npos && name.find('.') == std::string::npos) {
    return load_fault_config(data_dir() / "config" / "faults" / (name + ".yaml"));
  }
  return load_fault_config(name);
}

}  // namespace errand::sim
