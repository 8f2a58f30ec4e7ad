// The frames contract's JSON: every field survives a round trip, and JSON of the wrong shape is
// refused with an error naming the field.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "errand/frames/json.hpp"

namespace errand::frames {
namespace {

nlohmann::json parse(const char* text) { return nlohmann::json::parse(text); }

Frame round_trip(const Frame& frame) { return frame_from_json(nlohmann::json::parse(to_json(frame).dump())); }

TEST(FrameJson, EveryVersionTwoFieldSurvivesARoundTrip) {
  Frame find;
  find.task = "find_object";
  find.category = "drink";
  find.at = "cabinet";
  find.quantity = Frame::all;
  find.pick = "heaviest";
  find.except = "milk";
  find.condition = true;
  Frame wait;
  wait.task = "wait";
  wait.wait_for = PersonRef{.name = "jane"};
  wait.seconds = 90;
  wait.at = "entrance";
  find.otherwise.push_back(wait);
  Frame grab;
  grab.task = "grab";
  grab.object = "apple";
  grab.quantity = 3;
  find.otherwise.push_back(grab);
  EXPECT_EQ(round_trip(find), find);
  EXPECT_EQ(round_trip(wait), wait);
  EXPECT_EQ(round_trip(grab), grab);
}

TEST(FrameJson, QuestionsAboutThingsPlacesAndPeopleRoundTrip) {
  Frame location;
  location.task = "tell_info";
  location.info = "location";
  location.about_thing = ThingRef{.object = "coke"};
  location.to_person = PersonRef{.me = true};
  EXPECT_EQ(round_trip(location), location);
  EXPECT_EQ(to_json(location).dump(),
            R"({"task":"tell_info","info":"location","about":{"object":"coke"},"to":"me"})");

  Frame contents;
  contents.task = "tell_info";
  contents.info = "contents";
  contents.about_thing = ThingRef{.at = "dinner table"};
  contents.to_person = PersonRef{.name = "jane"};
  EXPECT_EQ(round_trip(contents), contents);

  Frame presence;
  presence.task = "tell_info";
  presence.info = "presence";
  presence.about = PersonRef{.name = "jane", .at = "kitchen"};
  presence.to_person = PersonRef{.me = true};
  EXPECT_EQ(round_trip(presence), presence);
  EXPECT_FALSE(round_trip(presence).about_thing.has_value());
}

TEST(FrameJson, VersionOneFramesKeepTheirShape) {
  auto frames = frames_from_json(parse(
      R"([{"task":"deliver","category":"food","to":{"pose":"standing","at":"kitchen"}},
          {"task":"navigate","to":"me"},{"task":"deliver","object":"cup","to":"me"}])"));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].to_person->pose, "standing");
  EXPECT_EQ(frames[1].to, "me");  // navigate to the operator's place: a PLACE
  EXPECT_TRUE(frames[2].to_person->me);
  EXPECT_EQ(frames[0].quantity, Frame::one);
  EXPECT_FALSE(frames[0].condition);
  EXPECT_EQ(to_json(frames[0]).dump(),
            R"({"task":"deliver","category":"food","to":{"pose":"standing","at":"kitchen"}})");
}

TEST(FrameJson, QuantityIsTwoOrMoreOrAll) {
  EXPECT_EQ(frame_from_json(parse(R"({"task":"grab","object":"cup","quantity":2})")).quantity, 2);
  EXPECT_EQ(frame_from_json(parse(R"({"task":"grab","object":"cup","quantity":"all"})")).quantity,
            Frame::all);
  EXPECT_EQ(frame_from_json(parse(R"({"task":"grab","object":"cup","quantity":4.0})")).quantity, 4);
  for (const char* bad :
       {R"({"task":"grab","quantity":1})", R"({"task":"grab","quantity":0})",
        R"({"task":"grab","quantity":-3})", R"({"task":"grab","quantity":2.5})",
        R"({"task":"grab","quantity":"some"})", R"({"task":"grab","quantity":true})",
        R"({"task":"grab","quantity":1e30})", R"({"task":"grab","quantity":18446744073709551615})"}) {
    try {
      (void)frame_from_json(parse(bad));
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("quantity"), std::string::npos) << error.what();
    }
  }
}

TEST(FrameJson, WrongShapesAreRefusedNamingTheField) {
  auto refused = [](const char* text, const char* field) {
    try {
      (void)frames_from_json(nlohmann::json::parse(text));
      ADD_FAILURE() << "accepted " << text;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << text << ": " << error.what();
    }
  };
  refused(R"([{"task":"wait","seconds":0}])", "seconds");
  refused(R"([{"task":"wait","seconds":"ten"}])", "seconds");
  refused(R"([{"task":"wait","for":"jane"}])", "for");
  refused(R"([{"task":"find_object","condition":"yes"}])", "condition");
  refused(R"([{"task":"find_object","otherwise":{"task":"grab"}}])", "array");
  refused(R"([{"task":"grab","pick":3}])", "pick");
  refused(R"([{"task":"grab"},{"object":"cup"}])", "step 2");
  refused(R"([{"task":"tell_info","about":7}])", "about");
  refused(R"({"task":"grab"})", "array");
}

TEST(FrameJson, DeeplyNestedAlternativesAreRefusedNotOverflowed) {
  std::string text = R"({"task":"grab"})";
  for (int i = 0; i < 40; ++i) text = R"({"task":"find_object","otherwise":[)" + text + "]}";
  EXPECT_THROW((void)frame_from_json(nlohmann::json::parse(text)), std::invalid_argument);
  std::string shallow = R"({"task":"grab"})";
  for (int i = 0; i < 3; ++i) shallow = R"({"task":"find_object","otherwise":[)" + shallow + "]}";
  EXPECT_EQ(frame_from_json(nlohmann::json::parse(shallow)).otherwise.size(), 1u);
}

TEST(FrameJson, SchemaVersionIsTwo) { EXPECT_EQ(schema_version, 2); }

}  // namespace
}  // namespace errand::frames
