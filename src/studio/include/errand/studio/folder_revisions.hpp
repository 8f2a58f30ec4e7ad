#pragma once
// The revision of a world folder as the studio counts it, kept across restarts and moved on by
// edits made outside the studio (a text editor on semantic.yaml, a new map from map_saver).
//
// The folder's fingerprint is a hash of the contents of the files a world is loaded from:
// semantic.yaml, knowledge.yaml, map.yaml and the image it names (other files in the folder, an
// editor's backups, do not count). They are read again only when one changed size or time. `.studio-revision` in the folder holds the last revision with the fingerprint
// it was counted at, so a restarted studio goes on from there, and one that finds the folder
// changed while it was down counts that change as a revision of its own. A tab that loaded the
// world before the change can then not save over it: its save is refused as stale.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace errand::studio {

inline constexpr const char* revision_file_name = ".studio-revision";

class FolderRevisions {
 public:
  // Reads `.studio-revision` (a missing or unreadable one starts at 1) and counts a change made
  // while no studio watched as one revision.
  explicit FolderRevisions(std::filesystem::path folder);

  [[nodiscard]] std::uint64_t revision() const { return revision_; }

  // True, with the revision moved on, when the folder no longer has the fingerprint last
  // counted: someone else changed it. The files are read again only when one of them changed
  // size or modification time.
  bool changed_outside();

  // After the studio itself wrote the folder (semantic.yaml with `semantic_written`): the next
  // revision, with the folder's fingerprint. When semantic.yaml no longer holds what the studio
  // wrote, someone wrote it just after: the next look counts that as a change of theirs.
  std::uint64_t saved(const std::string& semantic_written);

  // Why `.studio-revision` could not be written (a read-only folder); empty when it was. The
  // count then lasts as long as the server.
  [[nodiscard]] const std::string& write_problem() const { return write_problem_; }

 private:
  void store();
  bool unchanged_since_last_look();
  // Reads the world's files again: their list (map.yaml names the image), each one's hash and
  // the fingerprint of them all.
  void read_files();

  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;       // semantic.yaml first; the image when map.yaml names one
  std::vector<std::uint64_t> file_hashes_;         // errand::stable_hash of each one's content
  std::string stat_key_;                            // the files' sizes and times when last looked at
  std::filesystem::file_time_type looked_at_{};     // when that was
  std::uint64_t revision_ = 1;
  std::uint64_t fingerprint_ = 0;
  std::string write_problem_;
};

}  // namespace errand::studio
