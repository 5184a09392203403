#pragma once
// Atomic file writes: a temp file in the target's directory, flushed, then renamed over the target.
// Every writer in skewlab (scene files, PNG frames, JSON reports) goes through this, so a crash,
// a full disk or a kill mid-write never leaves a truncated file under the final name.
// What it does NOT do: create missing directories or make the directory entry durable (no fsync
// of the directory).
#include <filesystem>
#include <string>
#include <string_view>

namespace skewlab {

/// Outcome of a write: empty error on success, else one line naming the path and the reason.
struct WriteResult {
  std::string error;
  explicit operator bool() const { return error.empty(); }
};

/// Writes `bytes` to `path` atomically: `path.tmp-<pid>-<n>` is written, fsync'd and renamed.
/// On any failure the temp file is removed and an existing file at `path` is left untouched.
WriteResult writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace skewlab
