#pragma once
// talk: says `text`, or answers parameter "topic" (self_introduction, time, date_today,
// date_tomorrow, team_name, team_country, team_affiliation, weekday, day_of_month) from the
// simulated clock and the sim config. Results: said.

#include <chrono>
#include <cmath>

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

// The sentence for a talk topic, or empty for a topic errand does not know.
inline std::string topic_sentence(const SimConfig& config, const std::string& topic, double now) {
  using namespace std::chrono;
  const std::string key = normalize_name(topic);
  const int start_minutes = std::stoi(config.start_time.substr(0, 2)) * 60 + std::stoi(config.start_time.substr(3, 2));
  const long minutes = start_minutes + static_cast<long>(std::floor(now / 60.0));
  const int days_later = static_cast<int>(minutes / (24 * 60));
  const year_month_day start{year{std::stoi(config.date.substr(0, 4))},
                             month{static_cast<unsigned>(std::stoi(config.date.substr(5, 2)))},
                             day{static_cast<unsigned>(std::stoi(config.date.substr(8, 2)))}};
  auto date_after = [&](int days) { return year_month_day{sys_days{start} + std::chrono::days{days_later + days}}; };
  auto describe = [](const year_month_day& date) {
    static const char* months[] = {"January", "February", "March", "April", "May", "June", "July",
                                   "August", "September", "October", "November", "December"};
    return std::string(months[static_cast<unsigned>(date.month()) - 1]) + " " +
           std::to_string(static_cast<unsigned>(date.day())) + ", " + std::to_string(static_cast<int>(date.year()));
  };
  static const char* weekdays[] = {"Sunday", "Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday"};
  if (key == "time") {
    char clock[16];
    std::snprintf(clock, sizeof clock, "%02d:%02d", static_cast<int>((minutes / 60) % 24), static_cast<int>(minutes % 60));
    return std::string("It is ") + clock + ".";
  }
  if (key == "date today") return "Today is " + describe(date_after(0)) + ".";
  if (key == "date tomorrow") return "Tomorrow is " + describe(date_after(1)) + ".";
  if (key == "weekday") return std::string("Today is ") + weekdays[weekday{sys_days{date_after(0)}}.c_encoding()] + ".";
  if (key == "day of month") return "Today is the " + std::to_string(static_cast<unsigned>(date_after(0).day())) + ".";
  if (key == "team name") return "My team is " + config.topics.team_name + ".";
  if (key == "team country") return "My team comes from " + config.topics.team_country + ".";
  if (key == "team affiliation") return "My team is from " + config.topics.team_affiliation + ".";
  if (key == "self introduction") return config.topics.self_introduction;
  return {};
}

class TalkTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"topic", tasks::ParameterType::text, "", "what to say something about when there is no text: time, date, day, a joke, ..."}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    std::string sentence = info.text;
    const std::string topic = parameter("topic");
    if (sentence.empty() && !topic.empty()) {
      sentence = topic_sentence(body().config(), topic, now);
      if (sentence.empty()) return fail(tasks::Reason::bad_request, "I know nothing to say about '" + topic + "'");
    }
    if (sentence.empty()) return fail(tasks::Reason::bad_request, "nothing to say was given");
    body().turn_to_listener(info.person);
    body().say(sentence);
    set_result("said", sentence);
    busy_for(body().speech_duration(sentence), now);
    set_info("saying: " + sentence);
  }
  void step(double now) override {
    set_progress(action_progress(now));
    if (!busy(now)) succeed("I said it");
  }
};

}  // namespace errand::sim
