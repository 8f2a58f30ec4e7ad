// A corpus of JSON lines, read and checked whole (corpus.hpp).
#include "errand/common/corpus.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace errand {

namespace {

using Json = nlohmann::ordered_json;

bool blank(std::string_view line) { return line.find_first_not_of(" \t\r") == std::string_view::npos; }

const char* kind_name(FieldKind kind) {
  switch (kind) {
    case FieldKind::string:
      return "a string";
    case FieldKind::text:
      return "a string with words";
    case FieldKind::boolean:
      return "true or false";
    case FieldKind::number:
      return "a number";
    case FieldKind::array:
      return "a list";
    case FieldKind::object:
      return "an object";
    case FieldKind::any:
      return "a value";
  }
  return "a value";
}

// What a value is, in the words of kind_name.
std::string value_name(const Json& value) {
  if (value.is_string()) return blank(value.get_ref<const std::string&>()) ? "a blank string" : "a string";
  if (value.is_boolean()) return "true or false";
  if (value.is_number()) return "a number";
  if (value.is_array()) return "a list";
  if (value.is_object()) return "an object";
  return "null";
}

bool of_kind(const Json& value, FieldKind kind) {
  switch (kind) {
    case FieldKind::string:
      return value.is_string();
    case FieldKind::text:
      return value.is_string() && !blank(value.get_ref<const std::string&>());
    case FieldKind::boolean:
      return value.is_boolean();
    case FieldKind::number:
      return value.is_number();
    case FieldKind::array:
      return value.is_array();
    case FieldKind::object:
      return value.is_object();
    case FieldKind::any:
      return true;
  }
  return false;
}

// nlohmann's message without its "[json.exception.parse_error.101] " tag, and without the "parse
// error at line 1, column 5: " that names a place the caller says better.
std::string parse_problem(const Json::exception& error) {
  std::string what = error.what();
  if (auto tag = what.find("] "); what.starts_with("[json.exception.") && tag != std::string::npos)
    what = what.substr(tag + 2);
  if (what.starts_with("parse error at line ")) {
    auto colon = what.find(": ", what.find("column "));
    if (colon != std::string::npos) what = what.substr(colon + 2);
  }
  return what;
}

// The object on one line, or a LoadError at it.
Json read_line(const std::string& name, std::size_t number, std::string_view line) {
  Json::parser_callback_t limit_depth = [](int depth, Json::parse_event_t /*event*/, Json& /*parsed*/) {
    if (depth > max_corpus_line_depth)
      throw std::length_error("nested deeper than " + std::to_string(max_corpus_line_depth) + " levels");
    return true;
  };
  Json entry;
  try {
    entry = Json::parse(line, limit_depth);
  } catch (const Json::parse_error& error) {
    throw LoadError({name, number, error.byte}, "not valid JSON: " + parse_problem(error));
  } catch (const std::length_error& error) {
    throw LoadError({name, number, 0}, error.what());
  } catch (const Json::exception& error) {
    // What else the parser refuses: a number too large for a double (1e99999).
    throw LoadError({name, number, 0}, "not valid JSON: " + parse_problem(error));
  }
  if (!entry.is_object())
    throw LoadError({name, number, 0},
                    std::string("a JSON ") + entry.type_name() + ", not an object {\"text\": ...}");
  return entry;
}

void check_fields(const std::string& name, std::size_t number, const Json& entry, const CorpusShape& shape) {
  for (const auto& field : shape.fields) {
    auto found = entry.find(field.name);
    if (found == entry.end()) {
      if (field.required) throw LoadError({name, number, 0}, "no \"" + field.name + "\" field");
      continue;
    }
    if (!of_kind(*found, field.kind))
      throw LoadError({name, number, 0}, "\"" + field.name + "\" must be " + kind_name(field.kind) +
                                             ", not " + value_name(*found));
  }
  if (!shape.check) return;
  try {
    shape.check(entry);
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& error) {
    throw LoadError({name, number, 0}, error.what());
  }
}

}  // namespace

std::string CorpusLine::string(const std::string& name, const std::string& otherwise) const {
  auto found = entry.find(name);
  return found != entry.end() && found->is_string() ? found->get<std::string>() : otherwise;
}

Corpus read_corpus_text(std::string name, std::string_view text, const CorpusShape& shape) {
  Corpus corpus;
  corpus.name = std::move(name);
  std::size_t number = 0;
  std::size_t start = 0;
  while (start < text.size() && (shape.limit == 0 || corpus.lines.size() < shape.limit)) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    auto line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    if (blank(line)) continue;
    Json entry = read_line(corpus.name, number, line);
    check_fields(corpus.name, number, entry, shape);
    corpus.lines.push_back({number, std::move(entry)});
  }
  return corpus;
}

Corpus read_corpus(const std::filesystem::path& file, const CorpusShape& shape) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError({file.string(), 0, 0}, "cannot read the corpus");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw LoadError({file.string(), 0, 0}, "the corpus could not be read to its end");
  return read_corpus_text(file.string(), text.view(), shape);
}

}  // namespace errand
