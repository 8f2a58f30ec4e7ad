#include "errand/transport/skill_host.hpp"

namespace errand::transport {

SkillHost::SkillHost(tasks::SkillServer& server, SkillEndpoint& endpoint)
    : server_(server), endpoint_(endpoint) {
  endpoint_.announce(server_.served_tasks());
}

void SkillHost::step(double now) {
  for (const auto& request : endpoint_.receive()) server_.handle(request, now);
  server_.update(now);
  for (const auto& status : server_.take_statuses()) endpoint_.publish(status);
}

}  // namespace errand::transport
