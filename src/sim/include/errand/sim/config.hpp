#pragma once
// Settings of errand's simulated robot: data/config/sim.yaml (speeds and durations of the
// robot's skills, what it knows to answer) and a fault file (data/config/faults/none.yaml,
// default.yaml or a user's own). docs/simulator.md documents every key. Unknown keys are
// errors: a misspelt key would otherwise silently do nothing.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace errand::sim {

struct TopicAnswers {
  std::string team_name = "errand";
  std::string team_country = "";
  std::string team_affiliation = "";
  std::string self_introduction = "I am a service robot. I can fetch things, guide people and answer questions.";
};

struct SimConfig {
  // Base.
  double robot_radius = 0.3;     // m; obstacles are inflated by this for planning
  double robot_speed = 0.5;      // m/s along the path
  double goal_tolerance = 0.25;  // m
  double reach = 1.2;            // m from a location's footprint or a person the arm reaches
  double approach_distance = 1.5;  // m: how far from a footprint a navigation goal may be
  double door_width = 0.9;       // m: the gap a closed door blocks when its passage is one point
  // Arm.
  double grasp_time = 4.0;       // s to grasp an object
  double place_time = 3.0;       // s to put it down or hand it over
  double retract_time = 1.5;     // s to bring the arm home (the cleanup of arm tasks)
  // Perception and speech.
  double perception_time = 2.0;  // s per look (find, count, describe, recognize, learn)
  // A look around a room (no location given) sees what is in sight within these ranges: the
  // line from the camera to the thing must not cross a wall of the occupancy grid. A look at a
  // location sees what stands on or in it (the robot must be within reach of it).
  double object_sight_range = 4.0;  // m
  double person_sight_range = 7.0;  // m
  double speaking_distance = 2.5;   // m: who is farther away does not hear what the robot says
  double door_open_time = 8.0;      // s the robot needs to open a closed door it can open
  double door_help_wait = 30.0;     // s the robot waits at a locked door after asking for help
  double door_help_time = 15.0;     // s until someone who comes has opened a locked door
  double words_per_second = 3.0; // speech output
  double listen_time = 3.0;      // s to hear one answer
  double hear_wait = 10.0;       // s hear waits for a scripted answer before "no_answer"
  // People.
  double person_speed = 0.4;     // m/s: people walking when followed or guided
  double follow_distance = 1.0;  // m the robot keeps behind a followed person
  // Talk topics and the answers the robot knows (questions and quizzes, normalized keys).
  TopicAnswers topics;
  std::string start_time = "10:00";      // clock time at simulated time 0, HH:MM
  std::string date = "2026-07-01";       // YYYY-MM-DD, for date_today / weekday
  std::map<std::string, std::string> answers;  // normalize_question(question) -> answer
  std::vector<std::string> hear_script;        // answers hear takes, in order, after the caller's
};

struct FaultConfig {
  double unreachable_rate = 0.0;            // chance a navigation reports "unreachable"
  std::vector<std::string> unreachable_targets{};  // ids or names that are never reachable
  double grasp_failure_rate = 0.0;          // chance a grasp reports "grasp_failed"
  double perception_miss_rate = 0.0;        // chance each thing in view is not seen
  double misclassification_rate = 0.0;     // chance a wrong object is taken for the one sought
  double freeze_rate = 0.0;                 // chance a run never reports (the planner's timeout ends it)
  std::vector<std::string> frozen_tasks{};  // task types whose every run freezes
  double false_detection_rate = 0.0;        // chance a look reports an object that is not there
  double closed_door_rate = 0.0;            // chance each door of the home is closed at the start
  double openable_door_share = 0.0;         // of the closed doors, the share the robot can open itself
  double door_help_rate = 0.0;              // chance someone comes to open a locked door when asked
  double person_walks_away_rate = 0.0;      // chance a person walks off while the robot approaches
  double mishear_rate = 0.0;                // chance an answer the robot hears is misheard
};

// How questions are compared: normalize_name without punctuation ("What is X?" = "what is x").
[[nodiscard]] std::string normalize_question(std::string_view question);

// Throw errand::LoadError (file, line, reason) on bad input.
[[nodiscard]] SimConfig parse_sim_config(std::string_view yaml_text, const std::string& file_name);
[[nodiscard]] SimConfig load_sim_config(const std::filesystem::path& file);
[[nodiscard]] FaultConfig parse_fault_config(std::string_view yaml_text, const std::string& file_name);
[[nodiscard]] FaultConfig load_fault_config(const std::filesystem::path& file);

// data_dir()/config/sim.yaml; data_dir()/config/faults/<name>.yaml for "none", "default", or a
// path to a user's file.
[[nodiscard]] SimConfig load_default_sim_config();
[[nodiscard]] FaultConfig load_faults(std::string_view name_or_path);

}  // namespace errand::sim
