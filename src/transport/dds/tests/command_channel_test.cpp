// Commands in words over std_msgs/String: plain text (ros2 topic pub) or JSON with an id, and
// command events out; a client notices when the planner goes away.
#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "errand/transport/dds/command_channel.hpp"
#include "errand/transport/dds/endpoints.hpp"

namespace errand::transport::dds {
namespace {

using testing::eventually;

DdsOptions options_for(std::uint32_t domain, std::string ros_namespace, std::string name) {
  DdsOptions options;
  options.domain = domain;
  options.ros_namespace = testing::unique_namespace(ros_namespace);
  options.name = std::move(name);
  return options;
}

TEST(CommandMessages, PlainTextAndJsonCommandsAreBothAccepted) {
  EXPECT_EQ(parse_command("go to the kitchen"), (CommandRequest{"", "go to the kitchen"}));
  EXPECT_EQ(parse_command(R"({"id": "c7", "text": "bring me a cup"})"), (CommandRequest{"c7", "bring me a cup"}));
  EXPECT_EQ(parse_command(encode_command({"x", "say hello"})), (CommandRequest{"x", "say hello"}));
  // JSON that is not a command is taken as words, as a person would have meant it.
  EXPECT_EQ(parse_command(R"({"text": 3})"), (CommandRequest{"", R"({"text": 3})"}));
  EXPECT_EQ(parse_command("{broken"), (CommandRequest{"", "{broken"}));
}

// A client's bytes that are not UTF-8 are echoed back with U+FFFD, never thrown on: a bad
// command must not take the planner down (it did: nlohmann::json::dump throws on them).
TEST(CommandMessages, TextThatIsNotUtf8IsSentWithReplacementCharacters) {
  const std::string bad = "go to the kitchen \x9d\xff";
  std::string encoded;
  ASSERT_NO_THROW(encoded = encode_event({"c1", bad, "rejected", false, "I did not understand \"" + bad + "\""}));
  auto decoded = decode_event(encoded);
  EXPECT_EQ(decoded.command, "go to the kitchen \xef\xbf\xbd\xef\xbf\xbd");
  ASSERT_NO_THROW(encoded = encode_command({"c2", bad}));
  EXPECT_EQ(parse_command(encoded).id, "c2");
}

TEST(CommandMessages, EventsRoundTripAndForeignTextIsRefused) {
  CommandEvent event{"c1", "go to the kitchen", "done", true, "I went to the kitchen."};
  EXPECT_EQ(decode_event(encode_event(event)), event);
  EXPECT_TRUE(event.final());
  EXPECT_FALSE((CommandEvent{"c1", "", "progress", false, ""}).final());
  EXPECT_THROW((void)decode_event("hello"), BadMessage);
  EXPECT_THROW((void)decode_event(R"({"id": "c1"})"), BadMessage);
  EXPECT_NE(new_command_id(), new_command_id());
}

TEST(CommandChannel, ACommandReachesThePlannerAndItsEventsComeBack) {
  testing::use_loopback_config();
  DdsTransport planner_process(options_for(50, "robot1", "planner"));
  DdsTransport client_process(options_for(50, "robot1", "client"));
  CommandServer server(planner_process);
  CommandClient client(client_process);
  ASSERT_TRUE(eventually([&] { return client.planner_present(); }));
  EXPECT_FALSE(client.planner_lost());

  client.send({"c1", "go to the kitchen"});
  std::vector<CommandRequest> commands;
  ASSERT_TRUE(eventually([&] {
    for (auto& command : server.take_commands()) commands.push_back(command);
    return !commands.empty();
  }));
  EXPECT_EQ(commands, (std::vector<CommandRequest>{{"c1", "go to the kitchen"}}));

  server.publish({"c1", "go to the kitchen", "accepted", false, ""});
  server.publish({"c1", "go to the kitchen", "done", true, "I am in the kitchen."});
  std::vector<CommandEvent> events;
  ASSERT_TRUE(eventually([&] {
    for (auto& event : client.take_events()) events.push_back(event);
    return events.size() >= 2;
  }));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event, "accepted");
  EXPECT_EQ(events[1], (CommandEvent{"c1", "go to the kitchen", "done", true, "I am in the kitchen."}));
}

TEST(CommandChannel, PlainTextCommandsGetAnIdFromThePlanner) {
  testing::use_loopback_config();
  DdsTransport planner_process(options_for(51, "robot1", "planner"));
  DdsTransport sender_process(options_for(51, "robot1", "sender"));
  CommandServer server(planner_process);
  // What `ros2 topic pub /robot1/command std_msgs/msg/String "data: ..."` sends.
  Writer<StringMessage> ros2_publisher(sender_process.participant(), ros_topic_name(testing::unique_namespace("robot1"), "command"),
                                       Qos().reliable().keep_last(7).volatile_durability());
  ASSERT_TRUE(eventually([&] { return ros2_publisher.matched_readers() > 0; }));
  ros2_publisher.write({"say hello"});
  std::vector<CommandRequest> commands;
  ASSERT_TRUE(eventually([&] {
    for (auto& command : server.take_commands()) commands.push_back(command);
    return !commands.empty();
  }));
  EXPECT_EQ(commands, (std::vector<CommandRequest>{{"planner#1", "say hello"}}));
}

TEST(CommandChannel, AClientNoticesWhenThePlannerLeaves) {
  testing::use_loopback_config();
  auto planner_process = std::make_unique<DdsTransport>(options_for(52, "robot1", "planner"));
  auto server = std::make_unique<CommandServer>(*planner_process);
  DdsTransport client_process(options_for(52, "robot1", "client"));
  CommandClient client(client_process);
  ASSERT_TRUE(eventually([&] { return client.planner_present(); }));
  server.reset();
  planner_process.reset();
  EXPECT_TRUE(eventually([&] { return client.planner_lost(); }));
}

}  // namespace
}  // namespace errand::transport::dds
