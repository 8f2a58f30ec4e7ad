// The simulated robot's skills: one line per task type (thesis 3.2.8: adding a task is one
// file and one line here; see docs/adding-a-task.md).

#include "errand/sim/simulated_robot.hpp"
#include "tasks/answer_task.hpp"
#include "tasks/count_task.hpp"
#include "tasks/deliver_task.hpp"
#include "tasks/describe_task.hpp"
#include "tasks/find_object_task.hpp"
#include "tasks/find_person_task.hpp"
#include "tasks/follow_task.hpp"
#include "tasks/grab_task.hpp"
#include "tasks/greet_task.hpp"
#include "tasks/guide_task.hpp"
#include "tasks/hear_task.hpp"
#include "tasks/learn_task.hpp"
#include "tasks/navigate_task.hpp"
#include "tasks/place_task.hpp"
#include "tasks/recognize_task.hpp"
#include "tasks/talk_task.hpp"
#include "tasks/tell_info_task.hpp"
#include "tasks/wait_task.hpp"
#include "tasks/wave_task.hpp"

namespace errand::sim {

void add_task_type_skills(tasks::TaskRegistry& registry, RobotBody& body);  // task_type_skills.cpp

void register_sim_tasks(tasks::TaskRegistry& registry, RobotBody& body) {
  registry.add<NavigateTask>("navigate", body);
  registry.add<FindObjectTask>("find_object", body);
  registry.add<GrabTask>("grab", body);
  registry.add<PlaceTask>("place", body);
  registry.add<DeliverTask>("deliver", body);
  registry.add<FindPersonTask>("find_person", body);
  registry.add<GreetTask>("greet", body);
  registry.add<FollowTask>("follow", body);
  registry.add<GuideTask>("guide", body);
  registry.add<TalkTask>("talk", body);
  registry.add<AnswerTask>("answer", body);
  registry.add<CountTask>("count", body);
  registry.add<DescribeTask>("describe", body);
  registry.add<TellInfoTask>("tell_info", body);
  registry.add<LearnTask>("learn", body);
  registry.add<RecognizeTask>("recognize", body);
  registry.add<HearTask>("hear", body);
  registry.add<WaveTask>("wave", body);
  registry.add<WaitTask>("wait", body);
  add_task_type_skills(registry, body);  // src/task_types/<type>/skill.cpp, listed by the build
}

}  // namespace errand::sim
