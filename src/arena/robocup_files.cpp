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
    std::string_view cell = row.substr(start, bar == std::string_view::npos ? std::string_view::npos : bar - start);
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
    } else if (is_separator_row(line)) {
      if (open_table == nullptr || !open_table->rows.empty()) {
        fail(file, number, "table separator row without a header row above it");
      }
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
    if (byte < 0x20 || byte == 0x7f || std::string_view("[](){}<>!#*`\\\"|").find(c) != std::string_view::npos) {
      fail(file, line, std::string(what) + " name '" + folded + "' contains '" + c + "'");
    }
  }
  return folded;
}

// The data rows of the single table of a one-column file (names.md, room_names.md).
std::vector<NamedRow> parse_single_column(std::string_view text, const std::string& file, const char* what) {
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
  for (const auto& row : table->rows) {
    for (std::size_t c = 1; c < row.cells.size(); ++c) {
      if (!row.cells[c].empty()) fail(file, row.line, std::string("expected one column (") + what + " name), found more");
    }
    std::string name = clean_name(row.cells.front(), file, row.line, what);
    auto [it, fresh] = seen.emplace(normalize_name(name), row.line);
    if (!fresh) {
      fail(file, row.line, std::string(what) + " '" + name + "' is listed twice (first on line " +
                               std::to_string(it->second) + ")");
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

std::size_t parse_number(std::string_view cell, const std::string& file, std::size_t line) {
  if (cell.empty() || cell.size() > 9 ||
      !std::all_of(cell.begin(), cell.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; })) {
    fail(file, line, "location number '" + std::string(cell) + "' is not a whole number");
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
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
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

std::vector<NamedRow> parse_names(std::string_view text, const std::string& file) {
  return parse_single_column(text, file, "person");
}

std::vector<NamedRow> parse_room_names(std::string_view text, const std::string& file) {
  return parse_single_column(text, file, "room");
}

const ObjectClass* find_class(const std::vector<ObjectClass>& classes, std::string_view category) {
  for (const auto& object_class : classes) {
    for (const auto* base : {&object_class.plural, &object_class.singular}) {
      if (same_name(category, *base) || same_name(category, *base + "s") || same_name(category, *base + "es")) {
        return &object_class;
      }
    }
  }
  return nullptr;
}

std::vector<ObjectClass> parse_objects(std::string_view text, const std::string& file) {
  std::vector<ObjectClass> classes;
  std::map<std::string, std::size_t> class_lines;
  std::map<std::string, std::size_t> object_lines;
  ObjectClass* current = nullptr;
  auto claim_class_name = [&](const std::string& name, std::size_t line) {
    auto [it, fresh] = class_lines.emplace(normalize_name(name), line);
    if (!fresh && it->second != line) {
      fail(file, line, "class name '" + name + "' is used twice (first on line " + std::to_string(it->second) + ")");
    }
  };
  for (auto& block : read_markdown(text, file)) {
    if (block.heading) {
      current = nullptr;
      const Heading& heading = *block.heading;
      if (!starts_with_word_class(heading.text)) continue;  // a title or other heading
      auto names = split_class_heading(heading.text);
      if (!names) fail(file, heading.line, "expected '# Class plural (singular)', found '# " + heading.text + "'");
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
    if (current == nullptr) fail(file, table.header.line, "object table outside a '# Class plural (singular)' section");
    for (const auto& row : table.rows) {
      std::string name = clean_name(row.cells.front(), file, row.line, "object");
      auto [it, fresh] = object_lines.emplace(normalize_name(name), row.line);
      if (!fresh) {
        fail(file, row.line, "object '" + name + "' is listed twice (first on line " + std::to_string(it->second) + ")");
      }
      current->objects.push_back({name, row.line});
    }
  }
  if (classes.empty()) fail(file, 0, "no '# Class plural (singular)' section");
  return classes;
}

LocationTable parse_locations(std::string_view text, const std::string& file, const std::vector<ObjectClass>& classes) {
  const auto blocks = read_markdown(text, file);
  const Table* table = nullptr;
  for (const auto& block : blocks) {
    if (!block.table) continue;
    if (table != nullptr) fail(file, block.table->header.line, "a second table; expected one table of locations");
    table = &*block.table;
  }
  if (table == nullptr) fail(file, 0, "no table of locations");
  LocationTable result;
  std::map<std::size_t, std::size_t> number_lines;
  std::map<std::string, std::size_t> name_lines;
  for (const auto& row : table->rows) {
    if (row.cells.size() < 2) fail(file, row.line, "expected | number | name | object category |");
    for (std::size_t c = 3; c < row.cells.size(); ++c) {
      if (!row.cells[c].empty()) fail(file, row.line, "more than three columns (number, name, object category)");
    }
    LocationRow location;
    location.line = row.line;
    location.number = parse_number(row.cells[0], file, row.line);
    std::string name_cell = row.cells[1];
    std::string category_cell = row.cells.size() > 2 ? row.cells[2] : std::string();
    std::size_t mark = lower_copy(name_cell).find("(p)");
    if (mark != std::string::npos) {
      location.placeable = true;
      std::string after(trim(std::string_view(name_cell).substr(mark + 3)));
      name_cell = name_cell.substr(0, mark);
      if (!after.empty()) {
        if (!category_cell.empty()) {
          fail(file, row.line, "unexpected text '" + after + "' after '(p)'");
        }
        const ObjectClass* object_class = find_class(classes, after);
        if (object_class == nullptr) {
          fail(file, row.line, "text '" + after + "' after '(p)' is not an object category of objects.md (" +
                                   class_list(classes) + "); is a '|' missing between the name and the category?");
        }
        result.repairs.push_back({Severity::warning, "", "missing_column_separator",
                                  "missing '|' between the location name and its category '" + after +
                                      "'; read as name '" + std::string(trim(name_cell)) + " (p)', category '" +
                                      after + "'",
                                  SourceLocation{file, row.line, 0}});
        category_cell = after;
      }
    }
    location.name = clean_name(name_cell, file, row.line, "location");
    if (!category_cell.empty()) {
      location.category = clean_name(category_cell, file, row.line, "category");
      if (find_class(classes, location.category) == nullptr) {
        fail(file, row.line, "unknown object category '" + location.category + "' (objects.md has " +
                                 class_list(classes) + ")");
      }
    }
    auto [number_it, fresh_number] = number_lines.emplace(location.number, row.line);
    if (!fresh_number) {
      fail(file, row.line, "location number " + std::to_string(location.number) + " is used twice (first on line " +
                               std::to_string(number_it->second) + ")");
    }
    auto [name_it, fresh_name] = name_lines.emplace(normalize_name(location.name), row.line);
    if (!fresh_name) {
      fail(file, row.line, "location '" + location.name + "' is listed twice (first on line " +
                               std::to_string(name_it->second) + ")");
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
    fail(file, line_of_offset(text, error.byte == 0 ? 0 : error.byte - 1), std::string("not valid JSON: ") + error.what());
  }
  if (!document.is_object() || !document.contains("rooms")) {
    fail(file, 1, "expected an object {\"rooms\": {\"room\": [\"location\", ...], ...}}");
  }
  const auto& rooms = document["rooms"];
  std::size_t cursor = 0;
  if (!rooms.is_object()) {
    fail(file, line_of_json_string(text, "rooms", cursor), "\"rooms\" must be an object of room name -> locations");
  }
  std::vector<RoomPlacement> placements;
  std::map<std::string, std::pair<std::string, std::size_t>> placed;  // location -> room, line
  for (const auto& [room, locations] : rooms.items()) {
    std::size_t room_line = line_of_json_string(text, room, cursor);
    RoomPlacement placement;
    placement.room = clean_name(room, file, room_line, "room");
    if (!locations.is_array()) fail(file, room_line, "the locations of room '" + room + "' must be a list of names");
    for (const auto& location : locations) {
      if (!location.is_string()) fail(file, room_line, "the locations of room '" + room + "' must be strings");
      std::size_t line = line_of_json_string(text, location.get<std::string>(), cursor);
      std::string name = clean_name(location.get<std::string>(), file, line, "location");
      auto [it, fresh] = placed.emplace(normalize_name(name), std::pair{placement.room, line});
      if (!fresh) {
        fail(file, line, "location '" + name + "' is placed twice (in '" + it->second.first + "' on line " +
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
std::filesystem::path arena_file(const std::filesystem::path& folder, const char* sub_folder, const char* name) {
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
  if (source.name.empty()) source.name = std::filesystem::absolute(folder).lexically_normal().parent_path().filename().string();
  auto names_path = arena_file(folder, "names", "names.md");
  auto rooms_path = arena_file(folder, "maps", "room_names.md");
  auto locations_path = arena_file(folder, "maps", "location_names.md");
  auto objects_path = arena_file(folder, "objects", "objects.md");
  source.people = parse_names(read_file(names_path), names_path.string());
  source.rooms = parse_room_names(read_file(rooms_path), rooms_path.string());
  source.objects_file = objects_path.string();
  source.classes = parse_objects(read_file(objects_path), source.objects_file);
  source.locations_file = locations_path.string();
  source.locations = parse_locations(read_file(locations_path), source.locations_file, source.classes);
  if (!rooms_file) return source;

  source.rooms_file = rooms_file->string();
  source.room_placements = parse_location_rooms(read_file(*rooms_file), source.rooms_file);
  for (const auto& placement : source.room_placements) {
    bool known_room = std::any_of(source.rooms.begin(), source.rooms.end(),
                                  [&](const NamedRow& room) { return same_name(room.name, placement.room); });
    std::size_t room_line = placement.locations.empty() ? 0 : placement.locations.front().line;
    if (!known_room) fail(source.rooms_file, room_line, "room '" + placement.room + "' is not in " + rooms_path.string());
    for (const auto& location : placement.locations) {
      bool known = std::any_of(source.locations.rows.begin(), source.locations.rows.end(),
                               [&](const LocationRow& row) { return same_name(row.name, location.name); });
      if (!known) {
        fail(source.rooms_file, location.line, "location '" + location.name + "' is not in " + source.locations_file);
      }
    }
  }
  return source;
}

}  // namespace errand::arena
