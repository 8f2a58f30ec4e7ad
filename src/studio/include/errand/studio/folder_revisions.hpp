#pragma once
// The revision of a world folder as the studio counts it, kept across restarts and moved on by
// edits made outside the studio (a text editor on semantic.yaml, a new map from map_saver).
//
// The folder's fingerprint is a hash of its visible files (semantic.yaml, map.yaml and its image,
// knowledge.yaml). `.studio-revision` in the folder holds the last revision with the fingerprint
// it was counted at, so a restarted studio goes on from there, and one that finds the folder
// changed while it was down counts that change as a revision of its own. A tab that loaded the
// world before the change can then not save over it: its save is refused as stale.

#include <cstdint>
#include <filesystem>
#include <string>

namespace errand::studio {

inline constexpr const char* revision_file_name = ".studio-revision";

// A 64-bit FNV-1a hash of the names and contents of the folder's regular files whose names do
// not start with '.', in name order. Change detection, not security.
[[nodiscard]] std::uint64_t folder_fingerprint(const std::filesystem::path& folder);

class FolderRevisions {
 public:
  // Reads `.studio-revision` (a missing or unreadable one starts at 1) and counts a change made
  // while no studio watched as one revision.
  explicit FolderRevisions(std::filesystem::path folder);

  [[nodiscard]] std::uint64_t revision() const { return revision_; }

  // True, with the revision moved on, when the folder no longer has the fingerprint last
  // counted: someone else changed it.
  bool changed_outside();

  // After the studio itself wrote the folder: the next revision, with the folder's fingerprint.
  std::uint64_t saved();

  // Why `.studio-revision` could not be written (a read-only folder); empty when it was. The
  // count then lasts as long as the server.
  [[nodiscard]] const std::string& write_problem() const { return write_problem_; }

 private:
  void store();

  std::filesystem::path folder_;
  std::uint64_t revision_ = 1;
  std::uint64_t fingerprint_ = 0;
  std::string write_problem_;
};

}  // namespace errand::studio
