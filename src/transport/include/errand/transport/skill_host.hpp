#pragma once
// Connects a tasks::SkillServer to a transport: announces the served types, and on each step
// hands the received requests to the server, advances it and publishes what it produced.

#include "errand/tasks/skill_server.hpp"
#include "errand/transport/transport.hpp"

namespace errand::transport {

class SkillHost {
 public:
  // Both must outlive the host. Announces the server's types at once.
  SkillHost(tasks::SkillServer& server, SkillEndpoint& endpoint);

  // Requests received so far are handled at `now`, then the server is updated to `now` and its
  // statuses are published.
  void step(double now);

 private:
  tasks::SkillServer& server_;
  SkillEndpoint& endpoint_;
};

}  // namespace errand::transport
