#include "errand/transport/dds/entities.hpp"

#include <charconv>
#include <cstdlib>
#include <string_view>

namespace errand::transport::dds {

dds_return_t check(dds_return_t code, const char* what) {
  if (code < 0) throw DdsError(std::string(what) + ": " + dds_strretcode(code));
  return code;
}

Entity::Entity(dds_entity_t handle, const char* what) : handle_(check(handle, what)) {}

Entity::~Entity() {
  if (handle_ > 0) dds_delete(handle_);
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

Qos::Qos() : qos_(dds_create_qos()) {}
Qos::~Qos() { dds_delete_qos(qos_); }
Qos::Qos(const Qos& other) : qos_(dds_create_qos()) { dds_copy_qos(qos_, other.qos_); }
Qos& Qos::operator=(const Qos& other) {
  if (this != &other) dds_copy_qos(qos_, other.qos_);
  return *this;
}

Qos& Qos::reliable(dds_duration_t max_blocking) {
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, max_blocking);
  return *this;
}
Qos& Qos::best_effort() {
  dds_qset_reliability(qos_, DDS_RELIABILITY_BEST_EFFORT, 0);
  return *this;
}
Qos& Qos::keep_all() {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return *this;
}
Qos& Qos::keep_last(int depth) {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}
Qos& Qos::volatile_durability() {
  dds_qset_durability(qos_, DDS_DURABILITY_VOLATILE);
  return *this;
}
Qos& Qos::transient_local() {
  dds_qset_durability(qos_, DDS_DURABILITY_TRANSIENT_LOCAL);
  return *this;
}
Qos& Qos::liveliness(dds_liveliness_kind_t kind, dds_duration_t lease) {
  dds_qset_liveliness(qos_, kind, lease);
  return *this;
}

Listener::Listener(void* argument) : listener_(dds_create_listener(argument)) {}
Listener::~Listener() { dds_delete_listener(listener_); }

dds_domainid_t default_domain() {
  const char* text = std::getenv("ROS_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return 0;
  std::string_view value(text);
  unsigned domain = 0;
  auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), domain);
  // Cyclone's default port mapping (7400 + 250 * domain) leaves room for domains 0..232.
  if (error != std::errc() || end != value.data() + value.size() || domain > 232) {
    throw DdsError("ROS_DOMAIN_ID: '" + std::string(value) + "' is not a domain id (0..232)");
  }
  return domain;
}

Entity make_participant(dds_domainid_t domain) {
  return Entity(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant");
}

}  // namespace errand::transport::dds
