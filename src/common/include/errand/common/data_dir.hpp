#pragma once
// Where errand's shipped data lives (data/knowledge, data/language, data/worlds): the
// ERRAND_DATA environment variable when set, else the data folder errand was built from, else
// the data folder installed beside the executable (../share/errand/data).

#include <filesystem>

namespace errand {

[[nodiscard]] std::filesystem::path data_dir();

}  // namespace errand
