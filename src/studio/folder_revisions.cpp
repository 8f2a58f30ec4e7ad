#include "errand/studio/folder_revisions.hpp"

#include <charconv>
#include <fstream>
#include <iterator>
#include <optional>
#include <system_error>

#include "errand/common/atomic_file.hpp"
#include "errand/common/random.hpp"
#include "errand/world/occupancy_grid.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::studio {

namespace {

// "revision fingerprint\n", both in decimal; anything else reads as nothing stored.
bool parse_stored(const std::string& text, std::uint64_t& revision, std::uint64_t& fingerprint) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  auto first = std::from_chars(begin, end, revision);
  if (first.ec != std::errc{} || first.ptr == end || *first.ptr != ' ') return false;
  auto second = std::from_chars(first.ptr + 1, end, fingerprint);
  return second.ec == std::errc{} && revision > 0;
}

// The image map.yaml names (relative paths from map.yaml's folder), when map.yaml parses.
std::optional<std::filesystem::path> map_image(const std::filesystem::path& folder) {
  try {
    auto map_yaml = folder / world::map_file_name;
    std::error_code error;
    if (!std::filesystem::exists(map_yaml, error)) return std::nullopt;
    std::filesystem::path image = world::parse_map_yaml(read_file(map_yaml), map_yaml.string()).image;
    return image.is_absolute() ? image : folder / image;
  } catch (const std::exception&) {
    return std::nullopt;  // map.yaml is in the hash by its content; loading it says what is wrong
  }
}

std::uint64_t content_hash(const std::filesystem::path& file) {
  try {
    return stable_hash(read_file(file));
  } catch (const std::exception&) {
    return 0;  // missing or unreadable: as good as absent
  }
}

}  // namespace

void FolderRevisions::read_files() {
  files_.clear();
  for (const char* name : {world::semantic_file_name, world::knowledge_file_name, world::map_file_name}) {
    files_.push_back(folder_ / name);
  }
  if (auto image = map_image(folder_)) files_.push_back(*image);
  file_hashes_.clear();
  std::string all;
  for (const auto& file : files_) {
    file_hashes_.push_back(content_hash(file));
    all += file.filename().string() + " " + std::to_string(file_hashes_.back()) + ";";
  }
  fingerprint_ = stable_hash(all);
}

FolderRevisions::FolderRevisions(std::filesystem::path folder) : folder_(std::move(folder)) {
  read_files();
  (void)unchanged_since_last_look();
  const std::uint64_t now = fingerprint_;
  std::ifstream in(folder_ / revision_file_name, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint64_t stored_revision = 0;
  std::uint64_t stored_fingerprint = 0;
  if (parse_stored(text, stored_revision, stored_fingerprint)) {
    revision_ = stored_fingerprint == now ? stored_revision : stored_revision + 1;
    if (stored_fingerprint != now) store();
  } else {
    store();
  }
}

// The sizes and modification times of the world's files: when none moved, nothing changed and
// the contents need not be read again (the page asks every two seconds). File times are coarse
// (a few milliseconds), so a file written within two seconds of the last look is read again
// anyway: a same-sized rewrite in the same tick is not missed (git's "racy" files).
bool FolderRevisions::unchanged_since_last_look() {
  std::string key;
  bool racy = false;
  for (const auto& file : files_) {
    std::error_code error;
    auto size = std::filesystem::file_size(file, error);
    key += error ? std::string("-") : std::to_string(size);
    auto time = std::filesystem::last_write_time(file, error);
    if (!error) {
      key += " " + std::to_string(time.time_since_epoch().count());
      racy = racy || time >= looked_at_ - std::chrono::seconds(2);
    }
    key += ";";
  }
  bool same = key == stat_key_ && !racy;
  stat_key_ = std::move(key);
  looked_at_ = std::filesystem::file_time_type::clock::now();
  return same;
}

bool FolderRevisions::changed_outside() {
  if (unchanged_since_last_look()) return false;
  std::uint64_t before = fingerprint_;
  read_files();
  if (fingerprint_ == before) return false;
  ++revision_;
  store();
  return true;
}

std::uint64_t FolderRevisions::saved(const std::string& semantic_written) {
  read_files();
  (void)unchanged_since_last_look();
  ++revision_;
  // Someone who wrote semantic.yaml right after the studio did is not the studio: the next look
  // (or the next start) must see a change, count it and load their version.
  if (file_hashes_.front() != stable_hash(semantic_written)) {
    fingerprint_ = 0;
    stat_key_.clear();
  }
  store();
  return revision_;
}

void FolderRevisions::store() {
  try {
    write_file_atomically(folder_ / revision_file_name,
                          std::to_string(revision_) + " " + std::to_string(fingerprint_) + "\n");
    write_problem_.clear();
  } catch (const std::exception& error) {
    write_problem_ = error.what();
  }
}

}  // namespace errand::studio
