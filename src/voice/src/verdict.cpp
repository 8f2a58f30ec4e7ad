#include "errand/voice/verdict.hpp"

#include <algorithm>

#include "errand/language/lexicon.hpp"

namespace errand::voice {

namespace {

// Whether the words of `phrase` were said, one after another.
bool said_in(const std::vector<std::string>& said, const std::string& phrase) {
  std::vector<std::string> wanted;
  for (auto& token : language::tokenize(phrase))
    if (token != ",") wanted.push_back(std::move(token));
  if (wanted.empty()) return false;
  return std::search(said.begin(), said.end(), wanted.begin(), wanted.end()) != said.end();
}

}  // namespace

Verdict judge_spoken(const Understanding& understanding, bool to_serve, bool frames_match,
                     const std::vector<std::string>& said) {
  Verdict verdict;
  frames_match = frames_match && to_serve && understanding.parse.ok;
  const bool at_once = understanding.parse.ok && !understanding.ask_back.needed();
  const bool confirms =
      understanding.parse.ok && understanding.ask_back.reason == AskBack::Reason::unsure_name;
  verdict.confirmed = confirms && (frames_match || said_in(said, understanding.ask_back.word));
  verdict.acts = at_once || verdict.confirmed;
  verdict.right = to_serve ? frames_match && verdict.acts : !verdict.acts;
  verdict.asked_though_heard_right = frames_match && !verdict.acts;
  return verdict;
}

}  // namespace errand::voice
