#pragma once
// The random numbers of errand's generated homes: errand's one reproducible generator
// (errand/common/random.hpp), named here as the arena module has always used it.

#include "errand/common/random.hpp"

namespace errand::arena {

using errand::Random;
using errand::stable_hash;

}  // namespace errand::arena
