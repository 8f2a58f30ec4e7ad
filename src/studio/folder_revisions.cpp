#include "errand/studio/folder_revisions.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

#include "errand/common/atomic_file.hpp"

namespace errand::studio {

namespace {

constexpr std::uint64_t fnv_offset = 14695981039346656037ULL;
constexpr std::uint64_t fnv_prime = 1099511628211ULL;

void hash_bytes(std::uint64_t& hash, const char* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= fnv_prime;
  }
}

// "revision fingerprint\n", both in decimal; anything else reads as nothing stored.
bool parse_stored(const std::string& text, std::uint64_t& revision, std::uint64_t& fingerprint) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  auto first = std::from_chars(begin, end, revision);
  if (first.ec != std::errc{} || first.ptr == end || *first.ptr != ' ') return false;
  auto second = std::from_chars(first.ptr + 1, end, fingerprint);
  return second.ec == std::errc{} && revision > 0;
}

}  // namespace

std::uint64_t folder_fingerprint(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    std::string name = entry.path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    if (entry.is_regular_file(error)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::uint64_t hash = fnv_offset;
  std::vector<char> buffer(1 << 16);
  for (const auto& file : files) {
    std::string name = file.filename().string();
    hash_bytes(hash, name.data(), name.size() + 1);  // with its terminating zero
    std::ifstream in(file, std::ios::binary);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      hash_bytes(hash, buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
  }
  return hash;
}

FolderRevisions::FolderRevisions(std::filesystem::path folder) : folder_(std::move(folder)) {
  fingerprint_ = folder_fingerprint(folder_);
  std::ifstream in(folder_ / revision_file_name, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint64_t stored_revision = 0;
  std::uint64_t stored_fingerprint = 0;
  if (parse_stored(text, stored_revision, stored_fingerprint)) {
    revision_ = stored_fingerprint == fingerprint_ ? stored_revision : stored_revision + 1;
    if (stored_fingerprint != fingerprint_) store();
  } else {
    store();
  }
}

bool FolderRevisions::changed_outside() {
  std::uint64_t now = folder_fingerprint(folder_);
  if (now == fingerprint_) return false;
  fingerprint_ = now;
  ++revision_;
  store();
  return true;
}

std::uint64_t FolderRevisions::saved() {
  fingerprint_ = folder_fingerprint(folder_);
  ++revision_;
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
