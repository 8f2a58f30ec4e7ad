#pragma once
// Readers for the arena data every RoboCup@Home competition publishes: markdown tables of person
// names (names/names.md), rooms (maps/room_names.md), locations (maps/location_names.md, with
// "(p)" marking where objects may be placed and a default object category column) and objects
// (objects/objects.md, "# Class plural (singular)" sections), plus the JSON file that says which
// room each location stands in. '_' in a name means a space ("hand_towel" is "hand towel").
//
// Every reader takes the text and the file name to report. The files are read as the organisers
// publish them, flaws and all: each flaw that has one meaning is repaired and reported as a
// warning with file and line, never a refusal. Placeholder and empty rows ("| 4 | - |") are
// skipped; a name listed twice is kept once (location rows are merged); rooms, locations and
// objects written with capitals are read in lower case ("TV table" is "tv table"); diacritics
// stay as written ("Gabriëlle"); an unknown category is dropped; extra cells are ignored. Only
// what is truly ambiguous or not a table at all throws errand::LoadError (file, line, reason):
// text after "(p)" that names no category, a second table, a row without a header.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/common/error.hpp"

namespace errand::arena {

// One name read from a table row, with the line it stands on (1-based).
struct NamedRow {
  std::string name;
  std::size_t line = 0;

  friend bool operator==(const NamedRow&, const NamedRow&) = default;
};

// One row of location_names.md.
struct LocationRow {
  std::size_t number = 0;  // the Number column
  std::string name;        // without the "(p)" mark, '_' read as a space
  bool placeable = false;  // marked "(p)"
  std::string category;    // the Object Category column as written ("drinks"), empty when none
  std::size_t line = 0;

  friend bool operator==(const LocationRow&, const LocationRow&) = default;
};

// One "# Class plural (singular)" section of objects.md.
struct ObjectClass {
  std::string plural;    // "cleaning supplies"
  std::string singular;  // "cleaning supply"
  std::size_t line = 0;  // of the heading
  std::vector<NamedRow> objects;

  friend bool operator==(const ObjectClass&, const ObjectClass&) = default;
};

// The rooms file: which locations stand in which room, in the file's order.
struct RoomPlacement {
  std::string room;
  std::vector<NamedRow> locations;  // line = where the name stands in the JSON text

  friend bool operator==(const RoomPlacement&, const RoomPlacement&) = default;
};

// A location table and what was repaired while reading it.
struct LocationTable {
  std::vector<LocationRow> rows;
  std::vector<Diagnostic> repairs;  // warnings with file and line
};

// The warnings go to `warnings` when it is given.
[[nodiscard]] std::vector<NamedRow> parse_names(std::string_view text, const std::string& file,
                                                std::vector<Diagnostic>* warnings = nullptr);
[[nodiscard]] std::vector<NamedRow> parse_room_names(std::string_view text, const std::string& file,
                                                     std::vector<Diagnostic>* warnings = nullptr);
[[nodiscard]] std::vector<ObjectClass> parse_objects(std::string_view text, const std::string& file,
                                                     std::vector<Diagnostic>* warnings = nullptr);

// `classes` are the object classes of the same arena: a row that lacks the '|' between the name
// and the category ("| 13 | cooking table (p) cleaning supplies |") is repaired when the text
// after "(p)" names one of them, and rejected with a LoadError otherwise.
[[nodiscard]] LocationTable parse_locations(std::string_view text, const std::string& file,
                                            const std::vector<ObjectClass>& classes);

[[nodiscard]] std::vector<RoomPlacement> parse_location_rooms(std::string_view text, const std::string& file);

// The name with the Latin letters' diacritics taken off ("Gabriëlle" -> "Gabrielle", "Müller"
// -> "Muller", "ß" -> "ss"); other text as it is. errand keeps the name as written and adds this
// as a synonym, so that people who speak or type it without the marks are understood.
[[nodiscard]] std::string without_diacritics(std::string_view name);

// The class a category as written in location_names.md refers to: its plural or singular name,
// or a plural made by adding "s" or "es" to either ("foods" for the class "food"). Names are
// compared with errand::same_name.
[[nodiscard]] const ObjectClass* find_class(const std::vector<ObjectClass>& classes,
                                            std::string_view category);

// Everything read from one arena folder.
struct ArenaSource {
  std::string name;  // the folder's name, e.g. "Incheon2026"
  std::vector<NamedRow> people;
  std::vector<NamedRow> rooms;
  LocationTable locations;
  std::vector<ObjectClass> classes;
  std::vector<RoomPlacement> room_placements;  // empty without a rooms file
  std::string locations_file;                  // the paths as reported in errors
  std::string rooms_file;
  std::string objects_file;
  std::vector<Diagnostic> warnings;  // every file's flaws, with file and line (locations.repairs too)
};

// Reads names/names.md, maps/room_names.md, maps/location_names.md and objects/objects.md under
// `folder`, and `rooms_file` when given. Throws LoadError naming a missing file, and for a file
// whose meaning is ambiguous.
[[nodiscard]] ArenaSource load_arena_source(const std::filesystem::path& folder,
                                            const std::optional<std::filesystem::path>& rooms_file);

}  // namespace errand::arena
