#pragma once
// Errors errand reports to its users. Every failure says what went wrong and where: the file and
// line of bad input, the entity id of an invalid world element, the word of a command not
// understood. Loaders throw LoadError; validators return Diagnostics.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace errand {

// Where in an input a problem was found. line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  std::size_t line = 0;
  std::size_t column = 0;

  // "file:line:column", leaving out what is unknown.
  [[nodiscard]] std::string to_string() const;
};

// Bad input that could not be loaded: a file that does not parse, a value of the wrong type,
// a reference to something that does not exist.
class LoadError : public std::runtime_error {
 public:
  LoadError(SourceLocation where, std::string reason);

  [[nodiscard]] const SourceLocation& where() const { return where_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  SourceLocation where_;
  std::string reason_;
};

enum class Severity { warning, error };

// One finding of a validator, about one entity (by id) or one place in a file.
struct Diagnostic {
  Severity severity = Severity::error;
  std::string entity;  // the id of what the finding is about, empty if it is about a file
  std::string code;    // machine-readable reason, e.g. "room_overlap"
  std::string message; // a sentence for a person
  SourceLocation where;
};

[[nodiscard]] bool has_errors(const std::vector<Diagnostic>& diagnostics);
[[nodiscard]] std::string to_string(Severity severity);

}  // namespace errand
