#pragma once
// errand's task messages over Eclipse Cyclone DDS, the middleware under ROS 2: the same
// Transport interface as the in-process one, so planner and skills do not change. Topics follow
// ROS 2's naming (rt/<namespace>/start_task, ... task_status, served_tasks) and types are
// errand_msgs::msg::dds_::<Type>_ in plain CDR, as rmw_cyclonedds_cpp expects.
//
// What DDS adds to the contract:
// - Each skill endpoint announces its types on served_tasks again every heartbeat period, with a
//   MANUAL_BY_TOPIC liveliness lease: when a skill process dies or its loop freezes, the lease
//   runs out, the planner endpoint stops counting its types as served, and every request still
//   open on them ends at once with status ERROR, reason "skill_server_lost".
// - A request for a type no live server serves is answered at once with reason "unknown_task"
//   (as the in-process SkillServer does), instead of waiting for an answer that never comes.
// - Request ids carry a random session prefix on the wire, so a restarted planner never takes a
//   status meant for its previous run as its own; statuses of other planners' requests come
//   through with their wire ids, which never equal an id this planner chose.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/transport/transport.hpp"

namespace errand::transport::dds {

// A request was open on a skill server whose liveliness lease ran out (it died or froze).
inline constexpr tasks::Reason skill_server_lost = tasks::Reason::skill_server_lost;

struct DdsOptions {
  std::optional<std::uint32_t> domain;  // unset: ROS_DOMAIN_ID, else 0
  std::string ros_namespace;            // the robot: topics are rt/<ros_namespace>/...
  std::string name;                     // names this process in messages; default "<host>/<pid>"
  double heartbeat_period = 0.25;       // seconds between served_tasks announcements
  double liveliness_lease = 3.0;        // seconds without a heartbeat before a server is lost
};

// One skill server as the planner side sees it.
struct ServerInfo {
  std::string name;
  std::vector<TaskType> types;
  std::vector<tasks::TaskDeclaration> tasks;  // the types with their declared parameters
  bool alive = false;  // its lease has not run out
  bool ready = false;  // it has matched all of this planner's request topics
};

class DdsPlannerEndpoint final : public PlannerEndpoint {
 public:
  struct Impl;
  explicit DdsPlannerEndpoint(std::unique_ptr<Impl> impl);
  ~DdsPlannerEndpoint() override;

  void send(const TaskRequest& request) override;
  [[nodiscard]] std::vector<TaskStatus> receive() override;
  [[nodiscard]] std::vector<TaskType> served_types() const override;
  [[nodiscard]] std::vector<TaskDeclaration> served_tasks() const override;

  // Every skill server heard of on this namespace, alive or not.
  [[nodiscard]] std::vector<ServerInfo> servers() const;
  // Called from receive() for each status of a request this endpoint did not send whose task
  // is still PERFORMING_TASK: a task left running by a planner that went away.
  void on_stray_task(std::function<void(const TaskStatus&)> handler);
  // Whether statuses of requests this endpoint did not send are returned by receive() (default
  // true: every planner endpoint sees every status, like the in-process transport).
  void deliver_foreign_statuses(bool deliver);
  // Stops a task by the wire id of its request, as seen in a stray status.
  void stop_stray(const TaskStatus& stray);

 private:
  std::unique_ptr<Impl> impl_;
};

class DdsTransport final : public Transport {
 public:
  // Joins the domain (one participant for this transport and all its endpoints). Throws
  // DdsError when DDS cannot start and std::invalid_argument for a bad namespace.
  explicit DdsTransport(DdsOptions options);
  ~DdsTransport() override;
  DdsTransport(const DdsTransport&) = delete;
  DdsTransport& operator=(const DdsTransport&) = delete;

  [[nodiscard]] std::unique_ptr<PlannerEndpoint> planner_endpoint() override;
  [[nodiscard]] std::unique_ptr<SkillEndpoint> skill_endpoint() override;
  // The planner endpoint with its DDS extras.
  [[nodiscard]] std::unique_ptr<DdsPlannerEndpoint> dds_planner_endpoint();

  [[nodiscard]] const DdsOptions& options() const;
  [[nodiscard]] std::uint32_t domain() const;
  // The participant's handle, to add further readers and writers (the command topics).
  [[nodiscard]] std::int32_t participant() const;

  struct Shared;

 private:
  std::shared_ptr<Shared> shared_;
};

}  // namespace errand::transport::dds
