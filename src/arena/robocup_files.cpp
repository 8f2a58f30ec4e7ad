#include "errand/arena/robocup_files.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <nlohmann/json.hpp>

#include "errand/common/atomic_file.hpp"
#include "errand/common/text.hpp"

namespace errand::arena {

namespace {

// ---------------------------------------------------------------------------------------------
// A small reader for the markdown the RoboCup files use: headings and pipe tables, each table a
// header row, a separator row (| --- | or :---:|:---:) and data rows. Other text is ignored.

struct TableRow {
  std::vector<std::string> cells;
  std::size_t line = 0;
};

struct Table {
  TableRow header;
  std::vector<TableRow> rows;
};

struct Heading {
  int level = 0;
  std::string text;
  std::size_t line = 0;
};

// Headings and tables in the order they appear.
struct Block {
  std::optional<Heading> heading;
  std::optional<Table> table;
};

[[noreturn]] void fail(const std::string& file, std::size_t line, std::string reason) {
  throw LoadError(SourceLocation{file, line, 0}, std::move(reason));
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

bool is_separator_row(std::string_view line) {
  bool has_dash = false;
  bool has_marker = false;
  for (char c : line) {
    if (c == '-') {
      has_dash = true;
    } else if (c == '|' || c == ':') {
      has_marker = true;
    } else if (c != ' ' && c != '\t') {
      return false;
    }
  }
  return has_dash && has_marker;
}

std::vector<std::string> split_cells(std::string_view line) {
  std::string_view row = trim(line);
  if (!row.empty() && row.front() == '|') row.remove_prefix(1);
  if (!row.empty() && row.back() == '|') row.remove_suffix(1);
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    std::size_t bar = row.find('|', start);
    std::string_view cell =
        row.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start);
    cells.emplace_back(trim(cell));
    if (bar == std::string_view::npos) break;
    start = bar + 1;
  }
  return cells;
}

std::vector<Block> read_markdown(std::string_view text, const std::string& file) {
  std::vector<Block> blocks;
  auto lines = split_lines(text);
  Table* open_table = nullptr;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::size_t number = i + 1;
    std::string_view line = trim(lines[i]);
    if (line.empty()) {
      open_table = nullptr;
    } else if (line.front() == '#') {
      open_table = nullptr;
      Heading heading;
      while (!line.empty() && line.front() == '#') {
        ++heading.level;
        line.remove_prefix(1);
      }
      heading.text = std::string(trim(line));
      heading.line = number;
      blocks.push_back({heading, std::nullopt});
    } else if (is_separator_row(line) && open_table == nullptr) {
      fail(file, number, "table separator row without a header row above it");
    } else if (line.find('|') != std::string_view::npos) {
      if (open_table != nullptr) {
        open_table->rows.push_back({split_cells(line), number});
        continue;
      }
      // A new table: this row is its header and the next line must be the separator.
      if (i + 1 >= lines.size() || !is_separator_row(trim(lines[i + 1]))) {
        fail(file, number, "table row without a header and a separator row (| --- |) above it");
      }
      blocks.push_back({std::nullopt, Table{{split_cells(line), number}, {}}});
      open_table = &*blocks.back().table;
      ++i;  // the separator
    } else {
      open_table = nullptr;  // free text such as a note under the table ends it
    }
  }
  return blocks;
}

// A name as the files write it: '_' means a space. Rejects what cannot be a name.
std::string clean_name(std::string_view cell, const std::string& file, std::size_t line, const char* what) {
  std::string name;
  for (char c : cell) name += c == '_' ? ' ' : c;
  name = std::string(trim(name));
  std::string folded;
  for (char c : name) {
    if (c == ' ' && !folded.empty() && folded.back() == ' ') continue;
    folded += c;
  }
  if (folded.empty()) fail(file, line, std::string("empty ") + what + " name");
  for (char c : folded) {
    auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f ||
        std::string_view("[](){}<>!#*`\\\"|").find(c) != std::string_view::npos) {
      fail(file, line, std::string(what) + " name '" + folded + "' contains '" + c + "'");
    }
  }
  return folded;
}

void warn(std::vector<Diagnostic>* warnings, const std::string& file, std::size_t line, const char* code,
          std::string message) {
  if (warnings != nullptr)
    warnings->push_back({Severity::warning, "", code, std::move(message), SourceLocation{file, line, 0}});
}

// A cell that holds no name: published files keep rows such as "| 4 | - |" for a location that
// was dropped, and blank cells.
bool is_placeholder(std::string_view cell) {
  std::string text = normalize_name(cell);
  if (text.empty()) return true;
  if (text == "n/a" || text == "na" || text == "tbd" || text == "none" || text == "?" || text == "...")
    return true;
  // Dashes of any width only: '-' (normalize_name made them spaces), en and em dashes.
  std::string_view rest = trim(cell);
  while (!rest.empty()) {
    if (rest.front() == '-' || rest.front() == ' ')
      rest.remove_prefix(1);
    else if (rest.substr(0, 3) == "\xe2\x80\x93" || rest.substr(0, 3) == "\xe2\x80\x94")
      rest.remove_prefix(3);
    else
      return false;
  }
  return true;
}

// Rooms, locations and objects are common nouns: "TV table" is the location "tv table". Only
// ASCII letters change; diacritics stay as written.
std::string lower_common_noun(const std::string& name, std::vector<Diagnostic>* warnings,
                              const std::string& file, std::size_t line, const char* what) {
  std::string lower = to_lower(name);
  if (lower != name) {
    warn(warnings, file, line, "name_lowercased",
         std::string(what) + " '" + name + "' is written with capitals; read as '" + lower + "'");
  }
  return lower;
}

// The data rows of the single table of a one-column file (names.md, room_names.md).
std::vector<NamedRow> parse_single_column(std::string_view text, const std::string& file, const char* what,
                                          std::vector<Diagnostic>* warnings) {
  const auto blocks = read_markdown(text, file);
  const Table* table = nullptr;
  for (const auto& block : blocks) {
    if (!block.table) continue;
    if (table != nullptr) {
      fail(file, block.table->header.line,
           std::string("a second table; expected one table of ") + what + " names (the first is on line " +
               std::to_string(table->header.line) + ")");
    }
    table = &*block.table;
  }
  if (table == nullptr) fail(file, 0, std::string("no table of ") + what + " names");
  std::vector<NamedRow> names;
  std::map<std::string, std::size_t> seen;
  const bool common_noun = std::string_view(what) != "person";
  for (const auto& row : table->rows) {
    if (is_placeholder(row.cells.front())) {
      warn(warnings, file, row.line, "placeholder_row",
           std::string("no ") + what + " name in this row ('" + row.cells.front() + "'); the row is skipped");
      continue;
    }
    for (std::size_t c = 1; c < row.cells.size(); ++c) {
      if (!row.cells[c].empty()) {
        warn(warnings, file, row.line, "extra_column",
             std::string("expected one column (") + what + " name); the text '" + row.cells[c] +
                 "' is ignored");
      }
    }
    std::string name = clean_name(row.cells.front(), file, row.line, what);
    if (common_noun) name = lower_common_noun(name, warnings, file, row.line, what);
    auto [it, fresh] = seen.emplace(normalize_name(name), row.line);
    if (!fresh) {
      warn(warnings, file, row.line, "duplicate_name",
           std::string(what) + " '" + name + "' is listed twice (first on line " +
               std::to_string(it->second) + "); kept once");
      continue;
    }
    names.push_back({name, row.line});
  }
  if (names.empty()) fail(file, table->header.line, std::string("the table lists no ") + what + " names");
  return names;
}

std::string lower_copy(std::string_view text) { return to_lower(text); }

// "Class cleaning_supplies (cleaning_supply)" -> plural, singular.
std::optional<std::pair<std::string, std::string>> split_class_heading(std::string_view text) {
  std::string_view rest = trim(text.substr(5));  // after "Class"
  if (rest.empty() || rest.back() != ')') return std::nullopt;
  std::size_t open = rest.rfind('(');
  if (open == std::string_view::npos || open == 0) return std::nullopt;
  std::string_view plural = trim(rest.substr(0, open));
  std::string_view singular = trim(rest.substr(open + 1, rest.size() - open - 2));
  if (plural.empty() || singular.empty()) return std::nullopt;
  return std::pair{std::string(plural), std::string(singular)};
}

bool starts_with_word_class(std::string_view text) {
  if (text.size() < 5 || lower_copy(text.substr(0, 5)) != "class") return false;
  return text.size() == 5 || text[5] == ' ' || text[5] == '\t';
}

// The Number column; nullopt when it holds no whole number (the number only orders the rows).
std::optional<std::size_t> parse_number(std::string_view cell) {
  if (cell.empty() || cell.size() > 9 || !std::all_of(cell.begin(), cell.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      })) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(std::stoul(std::string(cell)));
}

std::string class_list(const std::vector<ObjectClass>& classes) {
  std::string list;
  for (const auto& object_class : classes) list += (list.empty() ? "" : ", ") + object_class.plural;
  return list.empty() ? "none" : list;
}

std::size_t line_of_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<std::size_t>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// The line of the next occurrence of "value" (quoted) at or after `from`; moves `from` past it.
std::size_t line_of_json_string(std::string_view text, const std::string& value, std::size_t& from) {
  std::string quoted = nlohmann::json(value).dump();
  std::size_t at = text.find(quoted, from);
  if (at == std::string_view::npos) at = text.find(quoted);
  if (at == std::string_view::npos) return 0;
  from = at + quoted.size();
  return line_of_offset(text, at);
}

}  // namespace

std::vector<NamedRow> parse_names(std::string_view text, const std::string& file,
                                  std::vector<Diagnostic>* warnings) {
  return parse_single_column(text, file, "person", warnings);
}

std::vector<NamedRow> parse_room_names(std::string_view text, const std::string& file,
                                       std::vector<Diagnostic>* warnings) {
  return parse_single_column(text, file, "room", warnings);
}

std::string without_diacritics(std::string_view name) {
  // Latin-1 Supplement (U+00C0..U+00FF), the letters people's and places' names use; each
  // two-byte UTF-8 sequence C3 xx maps to ASCII.
  static constexpr std::string_view latin1 =
      "AAAAAAACEEEEIIII"   // C0..CF (C6 = AE, handled below)
      "DNOOOOO*OUUUUYTs"   // D0..DF (D7 = multiplication sign, DE = Thorn, DF = sharp s)
      "aaaaaaaceeeeiiii"   // E0..EF
      "dnooooo/ouuuuyty";  // F0..FF
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    auto byte = static_cast<unsigned char>(name[i]);
    if (byte == 0xC3 && i + 1 < name.size()) {
      auto next = static_cast<unsigned char>(name[i + 1]);
      if (next >= 0x80 && next <= 0xBF) {
        unsigned code = 0xC0u + (next - 0x80u);
        char ascii = latin1[code - 0xC0u];
        if (code == 0xC6)
          out += "AE";
        else if (code == 0xE6)
          out += "ae";
        else if (code == 0xDF)
          out += "ss";
        else if (code == 0xD7 || code == 0xF7)
          out.append(name.substr(i, 2));  // not letters
        else
          out += ascii;
        ++i;
        continue;
      }
    }
    out += name[i];
  }
  return out;
}

const ObjectClass* find_class(const std::vector<ObjectClass>& classes, std::string_view category) {
  for (const auto& object_class : classes) {
    for (const auto* base : {&object_class.plural, &object_class.singular}) {
      if (same_name(category, *base) || same_name(category, *base + "s") ||
          same_name(category, *base + "es")) {
        return &object_class;
      }
    }
  }
  return nullptr;
}

std::vector<ObjectClass> parse_objects(std::string_view text, const std::string& file,
                                       std::vector<Diagnostic>* warnings) {
  std::vector<ObjectClass> classes;
  std::map<std::string, std::size_t> class_lines;
  std::map<std::string, std::pair<std::size_t, std::string>> object_lines;  // name -> line, class
  ObjectClass* current = nullptr;
  auto claim_class_name = [&](const std::string& name, std::size_t line) {
    auto [it, fresh] = class_lines.emplace(normalize_name(name), line);
    if (!fresh && it->second != line) {
      fail(file, line,
           "class name '" + name + "' is used twice (first on line " + std::to_string(it->second) + ")");
    }
  };
  for (auto& block : read_markdown(text, file)) {
    if (block.heading) {
      current = nullptr;
      const Heading& heading = *block.heading;
      if (!starts_with_word_class(heading.text)) continue;  // a title or other heading
      auto names = split_class_heading(heading.text);
      if (!names)
        fail(file, heading.line, "expected '# Class plural (singular)', found '# " + heading.text + "'");
      ObjectClass object_class;
      object_class.plural = clean_name(names->first, file, heading.line, "class");
      object_class.singular = clean_name(names->second, file, heading.line, "class");
      object_class.line = heading.line;
      claim_class_name(object_class.plural, heading.line);
      claim_class_name(object_class.singular, heading.line);
      classes.push_back(std::move(object_class));
      current = &classes.back();
      continue;
    }
    const Table& table = *block.table;
    if (current == nullptr)
      fail(file, table.header.line, "object table outside a '# Class plural (singular)' section");
    for (const auto& row : table.rows) {
      if (is_placeholder(row.cells.front())) {
        warn(warnings, file, row.line, "placeholder_row",
             "no object name in this row ('" + row.cells.front() + "'); the row is skipped");
        continue;
      }
      std::string name = clean_name(row.cells.front(), file, row.line, "object");
      name = lower_common_noun(name, warnings, file, row.line, "object");
      auto [it, fresh] = object_lines.emplace(normalize_name(name), std::pair{row.line, current->plural});
      if (!fresh) {
        std::string where =
            it->second.second == current->plural ? "" : " in class '" + it->second.second + "'";
        warn(warnings, file, row.line, "duplicate_name",
             "object '" + name + "' is listed twice (first on line " + std::to_string(it->second.first) +
                 where + "); kept once, as first listed");
        continue;
      }
      current->objects.push_back({name, row.line});
    }
  }
  if (classes.empty()) fail(file, 0, "no '# Class plural (singular)' section");
  return classes;
}

LocationTable parse_locations(std::string_view text, const std::string& file,
                              const std::vector<ObjectClass>& classes) {
  const auto blocks = read_markdown(text, file);
  const Table* table = nullptr;
  for (const auto& block : blocks) {
    if (!block.table) continue;
    if (table != nullptr)
      fail(file, block.table->header.line, "a second table; expected one table of locations");
    table = &*block.table;
  }
  if (table == nullptr) fail(file, 0, "no table of locations");
  LocationTable result;
  std::vector<Diagnostic>* warnings = &result.repairs;
  std::map<std::size_t, std::size_t> number_lines;
  std::map<std::string, std::size_t> name_index;  // normalized name -> index in result.rows
  for (const auto& row : table->rows) {
    if (row.cells.size() < 2 || is_placeholder(row.cells[1])) {
      warn(warnings, file, row.line, "placeholder_row",
           std::string("no location name in this row") +
               (row.cells.size() < 2 ? "" : " ('" + row.cells[1] + "')") + "; the row is skipped");
      continue;
    }
    for (std::size_t c = 3; c < row.cells.size(); ++c) {
      if (!row.cells[c].empty()) {
        warn(warnings, file, row.line, "extra_column",
             "more than three columns (number, name, object category); the text '" + row.cells[c] +
                 "' is ignored");
      }
    }
    LocationRow location;
    location.line = row.line;
    if (auto number = parse_number(row.cells[0])) {
      location.number = *number;
    } else {
      warn(warnings, file, row.line, "bad_number",
           "location number '" + row.cells[0] + "' is not a whole number; the row is read without it");
    }
    std::string name_cell = row.cells[1];
    std::string category_cell = row.cells.size() > 2 ? row.cells[2] : std::string();
    std::size_t mark = lower_copy(name_cell).find("(p)");
    if (mark != std::string::npos) {
      location.placeable = true;
      std::string after(trim(std::string_view(name_cell).substr(mark + 3)));
      name_cell = name_cell.substr(0, mark);
      if (!after.empty()) {
        // Text after the mark and a category column too, or text that names no category: is it
        // part of the name or a category? That is truly ambiguous, so it is refused.
        if (!category_cell.empty()) {
          fail(file, row.line, "unexpected text '" + after + "' after '(p)'");
        }
        const ObjectClass* object_class = find_class(classes, after);
        if (object_class == nullptr) {
          fail(file, row.line,
               "text '" + after + "' after '(p)' is not an object category of objects.md (" +
                   class_list(classes) + "); is a '|' missing between the name and the category?");
        }
        warn(warnings, file, row.line, "missing_column_separator",
             "missing '|' between the location name and its category '" + after + "'; read as name '" +
                 std::string(trim(name_cell)) + " (p)', category '" + after + "'");
        category_cell = after;
      }
    }
    if (is_placeholder(name_cell)) {
      warn(warnings, file, row.line, "placeholder_row", "no location name before '(p)'; the row is skipped");
      continue;
    }
    location.name = lower_common_noun(clean_name(name_cell, file, row.line, "location"), warnings, file,
                                      row.line, "location");
    if (!category_cell.empty() && !is_placeholder(category_cell)) {
      std::string category = clean_name(category_cell, file, row.line, "category");
      if (find_class(classes, category) == nullptr) {
        warn(warnings, file, row.line, "unknown_category",
             "unknown object category '" + category + "' (objects.md has " + class_list(classes) +
                 "); the location is read without a category");
      } else {
        location.category = category;
      }
    }
    auto [name_it, fresh_name] = name_index.emplace(normalize_name(location.name), result.rows.size());
    if (!fresh_name) {
      LocationRow& first = result.rows[name_it->second];
      std::string merged;
      if (location.placeable && !first.placeable) merged += "; objects may be placed on it ('(p)')";
      if (first.category.empty() && !location.category.empty())
        merged += "; its category is '" + location.category + "'";
      warn(warnings, file, row.line, "duplicate_name",
           "location '" + location.name + "' is listed twice (first on line " + std::to_string(first.line) +
               "); the rows are merged" + merged);
      first.placeable = first.placeable || location.placeable;
      if (first.category.empty()) first.category = location.category;
      continue;
    }
    if (location.number != 0) {
      auto [number_it, fresh_number] = number_lines.emplace(location.number, row.line);
      if (!fresh_number) {
        warn(warnings, file, row.line, "duplicate_number",
             "location number " + std::to_string(location.number) + " is used twice (first on line " +
                 std::to_string(number_it->second) + ")");
      }
    }
    result.rows.push_back(std::move(location));
  }
  if (result.rows.empty()) fail(file, table->header.line, "the table lists no locations");
  return result;
}

std::vector<RoomPlacement> parse_location_rooms(std::string_view text, const std::string& file) {
  nlohmann::ordered_json document;
  try {
    document = nlohmann::ordered_json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& error) {
    fail(file, line_of_offset(text, error.byte == 0 ? 0 : error.byte - 1),
         std::string("not valid JSON: ") + error.what());
  } catch (const nlohmann::json::exception& error) {
    // The parser's other refusal: a number no double holds (1e99999); it says which.
    fail(file, 0, std::string("not valid JSON: ") + error.what());
  }
  if (!document.is_object() || !document.contains("rooms")) {
    fail(file, 1, "expected an object {\"rooms\": {\"room\": [\"location\", ...], ...}}");
  }
  const auto& rooms = document["rooms"];
  std::size_t cursor = 0;
  if (!rooms.is_object()) {
    fail(file, line_of_json_string(text, "rooms", cursor),
         "\"rooms\" must be an object of room name -> locations");
  }
  std::vector<RoomPlacement> placements;
  std::map<std::string, std::pair<std::string, std::size_t>> placed;  // location -> room, line
  for (const auto& [room, locations] : rooms.items()) {
    std::size_t room_line = line_of_json_string(text, room, cursor);
    RoomPlacement placement;
    placement.room = clean_name(room, file, room_line, "room");
    if (!locations.is_array())
      fail(file, room_line, "the locations of room '" + room + "' must be a list of names");
    for (const auto& location : locations) {
      if (!location.is_string())
        fail(file, room_line, "the locations of room '" + room + "' must be strings");
      std::size_t line = line_of_json_string(text, location.get<std::string>(), cursor);
      std::string name = clean_name(location.get<std::string>(), file, line, "location");
      auto [it, fresh] = placed.emplace(normalize_name(name), std::pair{placement.room, line});
      if (!fresh) {
        fail(file, line,
             "location '" + name + "' is placed twice (in '" + it->second.first + "' on line " +
                 std::to_string(it->second.second) + ")");
      }
      placement.locations.push_back({name, line});
    }
    placements.push_back(std::move(placement));
  }
  return placements;
}

namespace {

// The path of one arena file: the RoboCup layout (maps/room_names.md), or the file alone in the
// folder for teams that keep them flat.
std::filesystem::path arena_file(const std::filesystem::path& folder, const char* sub_folder,
                                 const char* name) {
  auto nested = folder / sub_folder / name;
  if (std::filesystem::exists(nested)) return nested;
  auto flat = folder / name;
  if (std::filesystem::exists(flat)) return flat;
  return nested;  // read_file reports it missing
}

}  // namespace

ArenaSource load_arena_source(const std::filesystem::path& folder,
                              const std::optional<std::filesystem::path>& rooms_file) {
  if (!std::filesystem::is_directory(folder)) {
    fail(folder.string(), 0, "not a folder of RoboCup@Home arena data");
  }
  ArenaSource source;
  source.name = std::filesystem::absolute(folder).lexically_normal().filename().string();
  if (source.name.empty())
    source.name = std::filesystem::absolute(folder).lexically_normal().parent_path().filename().string();
  auto names_path = arena_file(folder, "names", "names.md");
  auto rooms_path = arena_file(folder, "maps", "room_names.md");
  auto locations_path = arena_file(folder, "maps", "location_names.md");
  auto objects_path = arena_file(folder, "objects", "objects.md");
  for (const auto& path : {names_path, rooms_path, locations_path, objects_path}) {
    if (!std::filesystem::exists(path)) {
      fail(path.string(), 0,
           "the arena folder has no " + path.filename().string() + " (looked for " + path.string() + " and " +
               (folder / path.filename()).string() + ")");
    }
  }
  source.people = parse_names(read_file(names_path), names_path.string(), &source.warnings);
  source.rooms = parse_room_names(read_file(rooms_path), rooms_path.string(), &source.warnings);
  source.objects_file = objects_path.string();
  source.classes = parse_objects(read_file(objects_path), source.objects_file, &source.warnings);
  source.locations_file = locations_path.string();
  source.locations = parse_locations(read_file(locations_path), source.locations_file, source.classes);
  source.warnings.insert(source.warnings.end(), source.locations.repairs.begin(),
                         source.locations.repairs.end());
  if (!rooms_file) return source;

  source.rooms_file = rooms_file->string();
  source.room_placements = parse_location_rooms(read_file(*rooms_file), source.rooms_file);
  for (const auto& placement : source.room_placements) {
    bool known_room = std::any_of(source.rooms.begin(), source.rooms.end(),
                                  [&](const NamedRow& room) { return same_name(room.name, placement.room); });
    std::size_t room_line = placement.locations.empty() ? 0 : placement.locations.front().line;
    if (!known_room)
      fail(source.rooms_file, room_line, "room '" + placement.room + "' is not in " + rooms_path.string());
    for (const auto& location : placement.locations) {
      bool known = std::any_of(source.locations.rows.begin(), source.locations.rows.end(),
                               [&](const LocationRow& row) { return same_name(row.name, location.name); });
      if (!known) {
        fail(source.rooms_file, location.line,
             "location '" + location.name + "' is not in " + source.locations_file);
      }
    }
  }
  return source;
}

}  // namespace errand::arena
