// Text written by errand's YAML writers reads back as written, whatever its characters; the
// rule also says "no" (plain) to text that needs no quotes, so files stay readable.
#include "errand/common/yaml_text.hpp"

#include <gtest/gtest.h>

namespace errand {
namespace {

// Writes {value: text, next: 1} as errand's writers do and reads `value` back.
std::string round_trip(const std::string& text) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "value" << YAML::Value;
  emit_yaml_text(out, text);
  out << YAML::Key << "next" << YAML::Value << 1 << YAML::EndMap;
  return YAML::Load(std::string(out.c_str()) + "\n")["value"].as<std::string>("<nothing>");
}

TEST(YamlText, EveryTextReadsBackAsWritten) {
  // "4\r" was found by the map.yaml fuzzer: written plain, the carriage return joined the line break.
  for (std::string text : {"4\r", "a\rb", "\r", "a\n", "\tmap", "map ", "null", "~", "NULL", "", "a\x01", "a\x7f",
                           "map.pgm", "kitchen table", "café"}) {
    EXPECT_EQ(round_trip(text), text) << "text of " << text.size() << " bytes";
  }
}

TEST(YamlText, OnlyTextThatWouldChangeIsQuoted) {
  EXPECT_TRUE(yaml_needs_quotes("4\r"));
  EXPECT_TRUE(yaml_needs_quotes("null"));
  EXPECT_TRUE(yaml_needs_quotes(" map"));
  EXPECT_TRUE(yaml_needs_quotes(""));
  EXPECT_FALSE(yaml_needs_quotes("map.pgm"));
  EXPECT_FALSE(yaml_needs_quotes("kitchen table"));
  EXPECT_FALSE(yaml_needs_quotes("nullable"));
}

}  // namespace
}  // namespace errand
