#pragma once
// errand's one way for a function to return a value or say why it could not: tl::expected
// (Debian's libexpected-dev, the C++23 std::expected interface). A function that can refuse
// returns expected<T, Why>; it never returns a bool and fills an out-parameter.
//
// Two kinds of failure are kept apart:
// - bad input (a file, a command, a request from the other side of a transport): an expected
//   holding the reason, or a LoadError for loaders, with a sentence for the user;
// - misuse (a programming error: a task asks for a parameter it never declared, a type is
//   registered twice): errand::Misuse, a std::logic_error that no user input can cause. It is
//   never turned into a user-facing refusal: the code must change.

#include <stdexcept>
#include <tl/expected.hpp>

namespace errand {

using tl::expected;
using tl::unexpected;

class Misuse : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace errand
