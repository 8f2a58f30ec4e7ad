// Feeds one input to every config parser of the simulated robot and the task contract.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "errand/common/error.hpp"
#include "errand/sim/config.hpp"
#include "errand/tasks/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)errand::sim::parse_sim_config(text, "fuzz.yaml");
  } catch (const errand::LoadError&) {
  }
  try {
    (void)errand::sim::parse_fault_config(text, "fuzz.yaml");
  } catch (const errand::LoadError&) {
  }
  try {
    (void)errand::tasks::parse_task_config(text, "fuzz.yaml");
  } catch (const errand::LoadError&) {
  }
  return 0;
}
