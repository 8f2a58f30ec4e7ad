#pragma once
// From a command string to task frames: errand's command parser. Stateless after construction
// and safe to call from several threads. Work is linear in the command's length; commands longer
// than max_words are refused with an error.

#include <memory>
#include <string_view>

#include "errand/language/frame.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/lexicon.hpp"
#include "errand/language/vocabulary.hpp"

namespace errand::language {

class Parser {
 public:
  static constexpr std::size_t max_words = 400;

  Parser(const Vocabulary& vocabulary, const LanguageFile& language);
  explicit Parser(std::shared_ptr<const Lexicon> lexicon);

  [[nodiscard]] ParseResult parse(std::string_view text) const;
  [[nodiscard]] const Lexicon& lexicon() const { return *lexicon_; }

 private:
  std::shared_ptr<const Lexicon> lexicon_;
};

}  // namespace errand::language
