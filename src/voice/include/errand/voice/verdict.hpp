#pragma once
// How errand's evaluation (`errand eval listen`) judges a spoken command: by what the robot does
// with it, as a referee would, not by the words it heard. "Please repeat the command." serves
// nothing, whatever frames were heard; "Did you say the sponge?" is answered by the operator,
// truthfully, and a yes lets the robot act on all its frames, right or not.

#include <string>
#include <vector>

#include "errand/voice/listener.hpp"

namespace errand::voice {

struct Verdict {
  bool acts = false;       // the robot acts on its frames, at once or after a confirmation answered yes
  bool confirmed = false;  // it asked "Did you say ...?" and the operator said yes
  // A command to serve (ok: true) acted on with the expected frames; a request to refuse (ok:
  // false) not acted on.
  bool right = false;
  bool asked_though_heard_right = false;  // asked again although the heard frames were the expected ones
};

// `to_serve`: the corpus line asks for the command to be served (ok: true); `frames_match`: the
// frames heard are the expected ones; `said`: the words said, as language::tokenize gives them.
[[nodiscard]] Verdict judge_spoken(const Understanding& understanding, bool to_serve, bool frames_match,
                                   const std::vector<std::string>& said);

}  // namespace errand::voice
