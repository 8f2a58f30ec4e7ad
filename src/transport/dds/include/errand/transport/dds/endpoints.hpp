#pragma once
// Typed DDS writers and readers of errand messages: Writer<tasks::StartTask> converts to the
// generated C type and writes; Reader<tasks::TaskStatus> takes and converts back.

#include <spdlog/spdlog.h>

#include <functional>
#include <string>
#include <vector>

#include "errand/transport/dds/entities.hpp"
#include "errand/transport/dds/wire.hpp"

namespace errand::transport::dds {

template <typename Message>
class Writer {
 public:
  Writer(dds_entity_t participant, const std::string& topic_name, const Qos& qos)
      : topic_(dds_create_topic(participant, &Wire<Message>::descriptor(), topic_name.c_str(), nullptr,
                                nullptr),
               "dds_create_topic"),
        writer_(dds_create_writer(participant, topic_.get(), qos.get(), nullptr), "dds_create_writer") {}

  void write(const Message& message) {
    OwnedSample<typename Wire<Message>::CType> sample(Wire<Message>::descriptor());
    to_wire(message, sample.get());
    check(dds_write(writer_.get(), &sample.get()), "dds_write");
  }

  // Renews a MANUAL_BY_TOPIC lease without sending data.
  void assert_liveliness() { check(dds_assert_liveliness(writer_.get()), "dds_assert_liveliness"); }

  // How many readers are matched right now (discovery has completed with them).
  [[nodiscard]] uint32_t matched_readers() const {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(writer_.get(), &status), "dds_get_publication_matched_status");
    return status.current_count;
  }

  [[nodiscard]] dds_entity_t handle() const { return writer_.get(); }

 private:
  Entity topic_;
  Entity writer_;
};

template <typename Message>
class Reader {
 public:
  Reader(dds_entity_t participant, const std::string& topic_name, const Qos& qos,
         const dds_listener_t* listener = nullptr)
      : topic_name_(topic_name),
        topic_(dds_create_topic(participant, &Wire<Message>::descriptor(), topic_name.c_str(), nullptr,
                                nullptr),
               "dds_create_topic"),
        reader_(dds_create_reader(participant, topic_.get(), qos.get(), listener), "dds_create_reader") {}

  // Hands every waiting message to on_message in arrival order; a sample that does not convert
  // (BadMessage) is dropped with a warning that names the topic. Returns how many were handed on.
  std::size_t take(const std::function<void(Message, const dds_sample_info_t&)>& on_message) {
    std::size_t handed = 0;
    take_all<typename Wire<Message>::CType>(
        reader_.get(), [&](const typename Wire<Message>::CType& sample, const dds_sample_info_t& info) {
          try {
            on_message(from_wire(sample), info);
            ++handed;
          } catch (const BadMessage& error) {
            spdlog::warn("warning: {}: dropped a sample: {}", topic_name_, error.what());
          }
        });
    return handed;
  }

  std::vector<Message> take() {
    std::vector<Message> messages;
    take([&](Message message, const dds_sample_info_t&) { messages.push_back(std::move(message)); });
    return messages;
  }

  [[nodiscard]] uint32_t matched_writers() const {
    dds_subscription_matched_status_t status{};
    check(dds_get_subscription_matched_status(reader_.get(), &status), "dds_get_subscription_matched_status");
    return status.current_count;
  }

  [[nodiscard]] dds_entity_t handle() const { return reader_.get(); }
  [[nodiscard]] const std::string& topic_name() const { return topic_name_; }

 private:
  std::string topic_name_;
  Entity topic_;
  Entity reader_;
};

}  // namespace errand::transport::dds
