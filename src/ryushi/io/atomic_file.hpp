#pragma once
// Atomic files: every file ryushi writes goes to a temporary name in the target's directory and
// is then renamed over the target (rename(2) is atomic within one file system). A reader, or a
// run that is interrupted, sees either the old file or the complete new one, never a part.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace ryushi::io {

struct AtomicWriteOptions {
  /// fsync the data before the rename (survives a power loss, not only a killed process).
  /// Off by default: snapshots are frequent and a killed run is the case that matters.
  bool fsync = false;
};

/// Write `path` atomically: `write(out)` fills a binary stream on a temporary file
/// `.NAME.tmp.PID.N` beside `path`, which is then renamed over `path`.
///
/// Errors (directory missing, no permission, disk full, a failed rename) are ryushi::Error
/// naming `path`. If `write` throws, the temporary file is removed, `path` keeps its old
/// content, and the exception propagates (a non-ryushi exception is rethrown as ryushi::Error
/// naming `path`).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           AtomicWriteOptions options = {});

/// Convenience: write `text` atomically to `path`.
void write_text_atomically(const std::filesystem::path& path, std::string_view text,
                           AtomicWriteOptions options = {});

}  // namespace ryushi::io
