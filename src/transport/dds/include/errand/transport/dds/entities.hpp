#pragma once
// RAII over Cyclone DDS's C API (dds/dds.h): errand talks to ROS 2's middleware without a C++
// binding (Debian ships none), so every entity handle, QoS object and reader loan is owned by a
// small C++ object here and released on every path, errors included.

#include <dds/dds.h>

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace errand::transport::dds {

// A DDS call failed: says which call and Cyclone's reason ("dds_create_participant: Error").
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws DdsError when a DDS return code is negative; returns it otherwise.
dds_return_t check(dds_return_t code, const char* what);

// Owns one entity handle (participant, topic, reader, writer, waitset) and deletes it, with all
// its children, on destruction. Move-only.
class Entity {
 public:
  Entity() = default;
  Entity(dds_entity_t handle, const char* what);
  ~Entity();
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  [[nodiscard]] dds_entity_t get() const { return handle_; }
  [[nodiscard]] explicit operator bool() const { return handle_ > 0; }

 private:
  dds_entity_t handle_ = 0;
};

// A QoS policy set, built fluently: Qos().reliable().keep_all().
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos& other);

  Qos& reliable(dds_duration_t max_blocking = DDS_SECS(1));
  Qos& best_effort();
  Qos& keep_all();
  Qos& keep_last(int depth);
  Qos& volatile_durability();
  Qos& transient_local();
  // AUTOMATIC: the process being alive is enough; MANUAL_BY_TOPIC: each write or
  // assert_liveliness() renews the lease, so a frozen loop is noticed too.
  Qos& liveliness(dds_liveliness_kind_t kind, dds_duration_t lease);

  [[nodiscard]] const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// Owns a listener object; set its callbacks with the dds_lset_* functions.
class Listener {
 public:
  explicit Listener(void* argument);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;
  [[nodiscard]] dds_listener_t* get() const { return listener_; }

 private:
  dds_listener_t* listener_;
};

// The domain a process joins: --domain when given, else ROS_DOMAIN_ID (as ROS 2 does), else 0.
// Throws DdsError for a ROS_DOMAIN_ID that is not a number in 0..232.
[[nodiscard]] dds_domainid_t default_domain();

// One participant on `domain`. Cyclone reads CYCLONEDDS_URI itself: errand never passes a
// configuration of its own, so the user's (or the test's) file always applies.
[[nodiscard]] Entity make_participant(dds_domainid_t domain);

// A sample of a generated C type whose strings and sequences were allocated by DDS (dds_alloc,
// dds_string_dup); frees them with dds_sample_free on destruction.
template <typename CType>
class OwnedSample {
 public:
  explicit OwnedSample(const dds_topic_descriptor_t& descriptor) : descriptor_(&descriptor) {}
  ~OwnedSample() { dds_sample_free(&sample_, descriptor_, DDS_FREE_CONTENTS); }
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  CType& get() { return sample_; }
  const CType& get() const { return sample_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  CType sample_{};
};

// Takes every available sample from `reader`, in arrival order, through a reader loan that is
// returned even when `on_sample` throws. Invalid samples (state changes without data) are
// skipped. Returns the number of valid samples handed to on_sample.
template <typename CType>
std::size_t take_all(dds_entity_t reader,
                     const std::function<void(const CType&, const dds_sample_info_t&)>& on_sample) {
  constexpr std::size_t batch = 32;
  std::size_t handled = 0;
  while (true) {
    void* samples[batch] = {};
    dds_sample_info_t infos[batch];
    dds_return_t count = check(dds_take(reader, samples, infos, batch, batch), "dds_take");
    if (count == 0) return handled;
    struct Loan {
      dds_entity_t reader;
      void** samples;
      dds_return_t count;
      ~Loan() { dds_return_loan(reader, samples, count); }
    } loan{reader, samples, count};
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      on_sample(*static_cast<const CType*>(samples[i]), infos[i]);
      ++handled;
    }
    if (static_cast<std::size_t>(count) < batch) return handled;
  }
}

}  // namespace errand::transport::dds
