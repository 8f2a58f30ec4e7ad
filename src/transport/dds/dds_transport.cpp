#include "errand/transport/dds/dds_transport.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <random>
#include <set>

#include "errand/transport/dds/endpoints.hpp"

namespace errand::transport::dds {

using tasks::CheckTaskStatus;
using tasks::RestartTask;
using tasks::StartTask;
using tasks::StopTask;

struct DdsTransport::Shared {
  DdsOptions options;
  std::uint32_t domain = 0;
  Entity participant;
};

namespace {

using SteadyClock = std::chrono::steady_clock;

dds_duration_t to_duration(double seconds) { return static_cast<dds_duration_t>(seconds * 1e9); }

std::string default_process_name() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "localhost");
  return std::string(host) + "/" + std::to_string(getpid());
}

std::string topic(const DdsOptions& options, std::string_view name) {
  return ros_topic_name(options.ros_namespace, name);
}

// Requests: every one must arrive, none may be replayed to a server that joins later (it would
// run a request meant for a server that is gone).
Qos request_qos() { return Qos().reliable().keep_all().volatile_durability(); }
// Statuses: a few are kept for readers that match late, so the first status of a request is
// not lost while discovery of the planner's reader completes.
Qos status_writer_qos() { return Qos().reliable().keep_last(32).transient_local(); }
Qos status_reader_qos() { return Qos().reliable().keep_all().transient_local(); }
Qos served_writer_qos(const DdsOptions& options) {
  return Qos().reliable().keep_last(1).transient_local().liveliness(DDS_LIVELINESS_MANUAL_BY_TOPIC,
                                                                    to_duration(options.liveliness_lease));
}
Qos served_reader_qos() { return Qos().reliable().keep_last(64).transient_local(); }

constexpr int session_shift = 40;  // local ids below 2^40; the top 24 bits name the session

std::uint64_t new_session_prefix() {
  std::random_device device;
  std::uint64_t bits = (static_cast<std::uint64_t>(device()) & 0xFFFFFFu) | 1u;  // never 0
  return bits << session_shift;
}

bool is_terminal(const TaskStatus& status) {
  return status.status == tasks::Status::SUCCESS || status.status == tasks::Status::ERROR;
}

TaskStatus error_status(std::uint64_t request_id, const TaskType& type, tasks::Reason reason,
                        std::string info) {
  TaskStatus status;
  status.request_id = request_id;
  status.type = type;
  status.status = tasks::Status::ERROR;
  status.state = tasks::State::ERROR;
  status.reason = reason;
  status.info = std::move(info);
  return status;
}

bool same_guid(const dds_guid_t& a, const dds_guid_t& b) { return std::memcmp(a.v, b.v, sizeof a.v) == 0; }

// The participants that have a reader matched with `writer`.
std::vector<dds_guid_t> matched_reader_participants(dds_entity_t writer) {
  dds_instance_handle_t handles[64];
  dds_return_t count = dds_get_matched_subscriptions(writer, handles, 64);
  std::vector<dds_guid_t> participants;
  for (dds_return_t i = 0; i < std::min<dds_return_t>(count, 64); ++i) {
    dds_builtintopic_endpoint_t* endpoint = dds_get_matched_subscription_data(writer, handles[i]);
    if (endpoint == nullptr) continue;
    participants.push_back(endpoint->participant_key);
    dds_builtintopic_free_endpoint(endpoint);
  }
  return participants;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Planner side

struct DdsPlannerEndpoint::Impl {
  // A change of one server's writer seen by the served_tasks reader's listener (a DDS thread).
  struct LivelinessEvent {
    dds_instance_handle_t writer;
    bool alive;
  };
  struct Server {
    ServerInfo info;
    std::optional<dds_guid_t> participant;
  };

  Impl(std::shared_ptr<DdsTransport::Shared> shared_state)
      : shared(std::move(shared_state)),
        listener(this),
        start_writer(participant(), topic(shared->options, Wire<StartTask>::topic), request_qos()),
        stop_writer(participant(), topic(shared->options, Wire<StopTask>::topic), request_qos()),
        restart_writer(participant(), topic(shared->options, Wire<RestartTask>::topic), request_qos()),
        check_writer(participant(), topic(shared->options, Wire<CheckTaskStatus>::topic), request_qos()),
        status_reader(participant(), topic(shared->options, Wire<TaskStatus>::topic), status_reader_qos()),
        served_reader(participant(), topic(shared->options, Wire<ServedTasks>::topic), served_reader_qos(),
                      install_listener()),
        session(new_session_prefix()) {}

  dds_entity_t participant() const { return shared->participant.get(); }

  const dds_listener_t* install_listener() {
    dds_lset_liveliness_changed(listener.get(), &Impl::on_liveliness_changed);
    dds_lset_subscription_matched(listener.get(), &Impl::on_subscription_matched);
    return listener.get();
  }

  static void on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* self) {
    auto* impl = static_cast<Impl*>(self);
    std::lock_guard lock(impl->events_mutex);
    if (status.alive_count_change < 0 || status.not_alive_count_change > 0) {
      impl->events.push_back({status.last_publication_handle, false});
    } else if (status.alive_count_change > 0) {
      impl->events.push_back({status.last_publication_handle, true});
    }
  }

  static void on_subscription_matched(dds_entity_t, const dds_subscription_matched_status_t status, void* self) {
    if (status.current_count_change >= 0) return;
    auto* impl = static_cast<Impl*>(self);
    std::lock_guard lock(impl->events_mutex);
    impl->events.push_back({status.last_publication_handle, false});
  }

  bool own(std::uint64_t wire_id) const {
    return wire_id != 0 && (wire_id >> session_shift) == (session >> session_shift);
  }
  std::uint64_t to_wire_id(std::uint64_t local_id) const { return local_id == 0 ? 0 : (session | local_id); }

  // Server bookkeeping: heartbeats, liveliness changes, readiness; requests on lost types end.
  void refresh() {
    served_reader.take([&](ServedTasks served, const dds_sample_info_t& info) {
      Server& server = servers[info.publication_handle];
      server.info.name = served.server;
      server.info.types.clear();
      for (const auto& task : served.tasks) server.info.types.push_back(task.type);
      server.info.tasks = std::move(served.tasks);
      server.info.alive = true;
      if (!server.participant) {
        if (auto* endpoint = dds_get_matched_publication_data(served_reader.handle(), info.publication_handle)) {
          server.participant = endpoint->participant_key;
          dds_builtintopic_free_endpoint(endpoint);
        }
      }
    });
    std::vector<LivelinessEvent> pending_events;
    {
      std::lock_guard lock(events_mutex);
      pending_events.swap(events);
    }
    for (const auto& event : pending_events) {
      auto found = servers.find(event.writer);
      if (found == servers.end()) continue;
      found->second.info.alive = event.alive;
      if (!event.alive) found->second.info.ready = false;
    }
    update_readiness();
    end_requests_on_lost_types();
  }

  void update_readiness() {
    bool any_unready = std::any_of(servers.begin(), servers.end(), [](const auto& entry) {
      return entry.second.info.alive && !entry.second.info.ready && entry.second.participant;
    });
    if (!any_unready) return;
    std::vector<std::vector<dds_guid_t>> matched;
    for (dds_entity_t writer : {start_writer.handle(), stop_writer.handle(), restart_writer.handle(),
                                check_writer.handle()}) {
      matched.push_back(matched_reader_participants(writer));
    }
    for (auto& entry : servers) {
      Server& server = entry.second;  // not a structured binding: clang 14 cannot capture those
      if (!server.info.alive || server.info.ready || !server.participant) continue;
      server.info.ready = std::all_of(matched.begin(), matched.end(), [&](const auto& participants) {
        return std::any_of(participants.begin(), participants.end(),
                           [&](const dds_guid_t& guid) { return same_guid(guid, *server.participant); });
      });
    }
  }

  std::set<TaskType> live_types() const {
    std::set<TaskType> types;
    for (const auto& [handle, server] : servers) {
      if (server.info.alive && server.info.ready) types.insert(server.info.types.begin(), server.info.types.end());
    }
    return types;
  }

  std::string lost_server_names(const TaskType& type) const {
    std::string names;
    for (const auto& [handle, server] : servers) {
      if (server.info.alive) continue;
      if (std::find(server.info.types.begin(), server.info.types.end(), type) == server.info.types.end()) continue;
      if (!names.empty()) names += ", ";
      names += "'" + server.info.name + "'";
    }
    return names.empty() ? std::string("its skill server") : "skill server " + names;
  }

  void end_requests_on_lost_types() {
    if (open_requests.empty()) return;
    auto types = live_types();
    for (auto it = open_requests.begin(); it != open_requests.end();) {
      const auto& [local_id, type] = *it;
      if (types.count(type) != 0) {
        ++it;
        continue;
      }
      synthesized.push_back(error_status(
          local_id, type, skill_server_lost,
          "the " + type + " task of request " + std::to_string(local_id) + " is lost: " +
              lost_server_names(type) + " stopped answering (it died or froze) on " +
              shared->options.ros_namespace));
      lost_requests.insert(local_id);
      it = open_requests.erase(it);
    }
  }

  // True when no live server serves `type`; answers the request with "unknown_task" then.
  bool refuse_unserved(std::uint64_t local_id, const TaskType& type) {
    if (live_types().count(type) != 0) return false;
    synthesized.push_back(error_status(local_id, type, tasks::Reason::unknown_task,
                                       "no skill server on " + shared->options.ros_namespace +
                                           " serves '" + type + "'"));
    return true;
  }

  void send(const TaskRequest& request) {
    refresh();
    if (const auto* start = std::get_if<StartTask>(&request)) {
      if (refuse_unserved(start->request_id, start->info.type)) return;
      StartTask wire = *start;
      wire.request_id = to_wire_id(start->request_id);
      open_requests[start->request_id] = start->info.type;
      start_writer.write(wire);
    } else if (const auto* stop = std::get_if<StopTask>(&request)) {
      if (refuse_unserved(stop->request_id, stop->type)) return;
      stop_writer.write({to_wire_id(stop->request_id), stop->type});
    } else if (const auto* restart = std::get_if<RestartTask>(&request)) {
      if (refuse_unserved(restart->request_id, restart->type)) return;
      if (restart->request_id != 0) open_requests[restart->request_id] = restart->type;
      restart_writer.write({to_wire_id(restart->request_id), restart->type});
    } else if (const auto* check_request = std::get_if<CheckTaskStatus>(&request)) {
      if (!check_request->type.empty() && refuse_unserved(0, check_request->type)) return;
      check_writer.write(*check_request);
    }
  }

  std::vector<TaskStatus> receive() {
    refresh();
    std::vector<TaskStatus> delivered;
    delivered.swap(synthesized);
    status_reader.take([&](TaskStatus status, const dds_sample_info_t&) {
      if (status.request_id == 0) {
        delivered.push_back(std::move(status));
        return;
      }
      if (!own(status.request_id)) {
        if (stray_handler && status.state == tasks::State::PERFORMING_TASK) stray_handler(status);
        if (deliver_foreign) delivered.push_back(std::move(status));
        return;
      }
      status.request_id &= (std::uint64_t{1} << session_shift) - 1;
      if (lost_requests.count(status.request_id) != 0) return;  // already ended as lost
      if (is_terminal(status)) open_requests.erase(status.request_id);
      delivered.push_back(std::move(status));
    });
    return delivered;
  }

  std::shared_ptr<DdsTransport::Shared> shared;
  std::mutex events_mutex;
  std::vector<LivelinessEvent> events;
  Listener listener;
  Writer<StartTask> start_writer;
  Writer<StopTask> stop_writer;
  Writer<RestartTask> restart_writer;
  Writer<CheckTaskStatus> check_writer;
  Reader<TaskStatus> status_reader;
  Reader<ServedTasks> served_reader;  // last: deleted first, so its listener stops before the rest goes
  std::uint64_t session;
  std::map<dds_instance_handle_t, Server> servers;
  std::map<std::uint64_t, TaskType> open_requests;  // local id -> type, until a final status
  std::set<std::uint64_t> lost_requests;
  std::vector<TaskStatus> synthesized;
  std::function<void(const TaskStatus&)> stray_handler;
  bool deliver_foreign = true;
};

DdsPlannerEndpoint::DdsPlannerEndpoint(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DdsPlannerEndpoint::~DdsPlannerEndpoint() = default;

void DdsPlannerEndpoint::send(const TaskRequest& request) { impl_->send(request); }
std::vector<TaskStatus> DdsPlannerEndpoint::receive() { return impl_->receive(); }

std::vector<TaskType> DdsPlannerEndpoint::served_types() const {
  impl_->refresh();
  auto types = impl_->live_types();
  return {types.begin(), types.end()};
}

std::vector<TaskDeclaration> DdsPlannerEndpoint::served_tasks() const {
  impl_->refresh();
  auto types = impl_->live_types();
  std::vector<TaskDeclaration> served;
  for (const auto& type : types) {
    TaskDeclaration declaration{type, {}};
    for (const auto& [handle, server] : impl_->servers) {
      if (!server.info.alive || !server.info.ready) continue;
      if (const auto* found = tasks::find_declaration(server.info.tasks, type)) {
        declaration = *found;
        break;
      }
    }
    served.push_back(std::move(declaration));
  }
  return served;
}

std::vector<ServerInfo> DdsPlannerEndpoint::servers() const {
  impl_->refresh();
  std::vector<ServerInfo> servers;
  for (const auto& [handle, server] : impl_->servers) servers.push_back(server.info);
  return servers;
}

void DdsPlannerEndpoint::on_stray_task(std::function<void(const TaskStatus&)> handler) {
  impl_->stray_handler = std::move(handler);
}

void DdsPlannerEndpoint::deliver_foreign_statuses(bool deliver) { impl_->deliver_foreign = deliver; }

void DdsPlannerEndpoint::stop_stray(const TaskStatus& stray) {
  impl_->stop_writer.write({stray.request_id, stray.type});
}

// ---------------------------------------------------------------------------------------------
// Skill side

namespace {

class DdsSkillEndpoint final : public SkillEndpoint {
 public:
  explicit DdsSkillEndpoint(std::shared_ptr<DdsTransport::Shared> shared)
      : shared_(std::move(shared)),
        start_reader_(participant(), topic(options(), Wire<StartTask>::topic), request_qos()),
        stop_reader_(participant(), topic(options(), Wire<StopTask>::topic), request_qos()),
        restart_reader_(participant(), topic(options(), Wire<RestartTask>::topic), request_qos()),
        check_reader_(participant(), topic(options(), Wire<CheckTaskStatus>::topic), request_qos()),
        status_writer_(participant(), topic(options(), Wire<TaskStatus>::topic), status_writer_qos()),
        served_writer_(participant(), topic(options(), Wire<ServedTasks>::topic), served_writer_qos(options())) {}

  // Requests of the four topics merged in the order they were written (source timestamps of
  // one planner's clock); requests for types this server does not serve are left to the server
  // that does.
  std::vector<TaskRequest> receive() override {
    heartbeat();
    struct Received {
      dds_time_t written;
      TaskRequest request;
    };
    std::vector<Received> received;
    auto collect = [&](auto& reader) {
      reader.take([&](auto message, const dds_sample_info_t& info) {
        received.push_back({info.source_timestamp, TaskRequest(std::move(message))});
      });
    };
    collect(start_reader_);
    collect(stop_reader_);
    collect(restart_reader_);
    collect(check_reader_);
    // Sorted by index, not by moving the requests around: cheaper, and g++ 12 misreads moves of
    // std::variant inside std::stable_sort as uses of uninitialised memory.
    std::vector<std::size_t> order(received.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return received[a].written < received[b].written; });
    std::vector<TaskRequest> requests;
    for (std::size_t i : order) {
      if (serves(tasks::request_type(received[i].request))) requests.push_back(std::move(received[i].request));
    }
    return requests;
  }

  void publish(const TaskStatus& status) override {
    status_writer_.write(status);
    heartbeat();
  }

  using SkillEndpoint::announce;
  void announce(const std::vector<TaskDeclaration>& tasks) override {
    announced_ = tasks;
    write_announcement();
  }

 private:
  dds_entity_t participant() const { return shared_->participant.get(); }
  const DdsOptions& options() const { return shared_->options; }

  bool serves(const TaskType& type) const {
    if (!announced_ || type.empty()) return true;
    return tasks::find_declaration(*announced_, type) != nullptr;
  }

  void write_announcement() {
    ServedTasks served;
    served.server = options().name;
    served.tasks = *announced_;
    served.stamp = std::chrono::duration<double>(SteadyClock::now().time_since_epoch()).count();
    served_writer_.write(served);
    last_heartbeat_ = SteadyClock::now();
  }

  // Called from the skill loop, so a loop that freezes stops renewing the lease.
  void heartbeat() {
    if (!announced_) return;
    if (SteadyClock::now() - last_heartbeat_ >= std::chrono::duration<double>(options().heartbeat_period)) {
      write_announcement();
    }
  }

  std::shared_ptr<DdsTransport::Shared> shared_;
  Reader<StartTask> start_reader_;
  Reader<StopTask> stop_reader_;
  Reader<RestartTask> restart_reader_;
  Reader<CheckTaskStatus> check_reader_;
  Writer<TaskStatus> status_writer_;
  Writer<ServedTasks> served_writer_;
  std::optional<std::vector<TaskDeclaration>> announced_;
  SteadyClock::time_point last_heartbeat_{};
};

}  // namespace

// ---------------------------------------------------------------------------------------------

DdsTransport::DdsTransport(DdsOptions options) : shared_(std::make_shared<Shared>()) {
  if (options.name.empty()) options.name = default_process_name();
  (void)ros_topic_name(options.ros_namespace, "check");  // validates the namespace before joining
  shared_->domain = options.domain ? *options.domain : default_domain();
  shared_->options = std::move(options);
  shared_->participant = make_participant(shared_->domain);
}

DdsTransport::~DdsTransport() = default;

std::unique_ptr<PlannerEndpoint> DdsTransport::planner_endpoint() { return dds_planner_endpoint(); }

std::unique_ptr<DdsPlannerEndpoint> DdsTransport::dds_planner_endpoint() {
  return std::make_unique<DdsPlannerEndpoint>(std::make_unique<DdsPlannerEndpoint::Impl>(shared_));
}

std::unique_ptr<SkillEndpoint> DdsTransport::skill_endpoint() {
  return std::make_unique<DdsSkillEndpoint>(shared_);
}

const DdsOptions& DdsTransport::options() const { return shared_->options; }
std::uint32_t DdsTransport::domain() const { return shared_->domain; }
std::int32_t DdsTransport::participant() const { return shared_->participant.get(); }

}  // namespace errand::transport::dds
