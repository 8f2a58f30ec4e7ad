#pragma once
// The default transport: queues in one process. A message is delivered to every endpoint of the
// other side that exists when it is sent, and each endpoint receives in send order, so a stepped
// run is deterministic. Endpoints may be created and destroyed at any time; the transport and
// its endpoints share the queues, so either may be destroyed first.

#include <memory>

#include "errand/transport/transport.hpp"

namespace errand::transport {

class InProcessTransport final : public Transport {
 public:
  InProcessTransport();
  ~InProcessTransport() override;

  [[nodiscard]] std::unique_ptr<PlannerEndpoint> planner_endpoint() override;
  [[nodiscard]] std::unique_ptr<SkillEndpoint> skill_endpoint() override;

  struct Bus;  // shared by the transport and its endpoints

 private:
  std::shared_ptr<Bus> bus_;
};

}  // namespace errand::transport
