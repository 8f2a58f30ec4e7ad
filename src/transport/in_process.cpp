#include "errand/transport/in_process.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <mutex>
#include <set>

namespace errand::transport {

// Each endpoint owns an inbox on the bus; sending appends to every inbox of the other side.
// A mutex keeps the queues sound should a caller step planner and skills on two threads, though
// errand itself steps them on one.
struct InProcessTransport::Bus {
  struct PlannerInbox {
    std::deque<TaskStatus> statuses;
  };
  struct SkillInbox {
    std::deque<TaskRequest> requests;
    std::vector<TaskDeclaration> announced;
  };

  std::mutex mutex;
  std::vector<std::shared_ptr<PlannerInbox>> planners;
  std::vector<std::shared_ptr<SkillInbox>> skills;
};

namespace {

using Bus = InProcessTransport::Bus;

template <class Inbox>
void detach(std::vector<std::shared_ptr<Inbox>>& inboxes, const std::shared_ptr<Inbox>& inbox) {
  inboxes.erase(std::remove(inboxes.begin(), inboxes.end(), inbox), inboxes.end());
}

class InProcessPlanner final : public PlannerEndpoint {
 public:
  explicit InProcessPlanner(std::shared_ptr<Bus> bus)
      : bus_(std::move(bus)), inbox_(std::make_shared<Bus::PlannerInbox>()) {
    std::lock_guard lock(bus_->mutex);
    bus_->planners.push_back(inbox_);
  }
  ~InProcessPlanner() override {
    std::lock_guard lock(bus_->mutex);
    detach(bus_->planners, inbox_);
  }

  void send(const TaskRequest& request) override {
    std::lock_guard lock(bus_->mutex);
    for (auto& skill : bus_->skills) skill->requests.push_back(request);
  }

  std::vector<TaskStatus> receive() override {
    std::lock_guard lock(bus_->mutex);
    std::vector<TaskStatus> statuses(std::make_move_iterator(inbox_->statuses.begin()),
                                     std::make_move_iterator(inbox_->statuses.end()));
    inbox_->statuses.clear();
    return statuses;
  }

  std::vector<TaskType> served_types() const override {
    std::lock_guard lock(bus_->mutex);
    std::set<TaskType> types;
    for (const auto& skill : bus_->skills) {
      for (const auto& task : skill->announced) types.insert(task.type);
    }
    return {types.begin(), types.end()};
  }

  std::vector<TaskDeclaration> served_tasks() const override {
    std::lock_guard lock(bus_->mutex);
    std::map<TaskType, TaskDeclaration> served;
    for (const auto& skill : bus_->skills) {
      for (const auto& task : skill->announced) served.emplace(task.type, task);
    }
    std::vector<TaskDeclaration> sorted;
    for (auto& [type, task] : served) sorted.push_back(std::move(task));
    return sorted;
  }

 private:
  std::shared_ptr<Bus> bus_;
  std::shared_ptr<Bus::PlannerInbox> inbox_;
};

class InProcessSkills final : public SkillEndpoint {
 public:
  explicit InProcessSkills(std::shared_ptr<Bus> bus)
      : bus_(std::move(bus)), inbox_(std::make_shared<Bus::SkillInbox>()) {
    std::lock_guard lock(bus_->mutex);
    bus_->skills.push_back(inbox_);
  }
  ~InProcessSkills() override {
    std::lock_guard lock(bus_->mutex);
    detach(bus_->skills, inbox_);
  }

  std::vector<TaskRequest> receive() override {
    std::lock_guard lock(bus_->mutex);
    std::vector<TaskRequest> requests(std::make_move_iterator(inbox_->requests.begin()),
                                      std::make_move_iterator(inbox_->requests.end()));
    inbox_->requests.clear();
    return requests;
  }

  void publish(const TaskStatus& status) override {
    std::lock_guard lock(bus_->mutex);
    for (auto& planner : bus_->planners) planner->statuses.push_back(status);
  }

  using SkillEndpoint::announce;
  void announce(const std::vector<TaskDeclaration>& tasks) override {
    std::lock_guard lock(bus_->mutex);
    inbox_->announced = tasks;
  }

 private:
  std::shared_ptr<Bus> bus_;
  std::shared_ptr<Bus::SkillInbox> inbox_;
};

}  // namespace

InProcessTransport::InProcessTransport() : bus_(std::make_shared<Bus>()) {}
InProcessTransport::~InProcessTransport() = default;

std::unique_ptr<PlannerEndpoint> InProcessTransport::planner_endpoint() {
  return std::make_unique<InProcessPlanner>(bus_);
}

std::unique_ptr<SkillEndpoint> InProcessTransport::skill_endpoint() {
  return std::make_unique<InProcessSkills>(bus_);
}

}  // namespace errand::transport
