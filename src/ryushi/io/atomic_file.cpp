#include "ryushi/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "ryushi/core/error.hpp"

namespace ryushi::io {
namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// A fresh name in the target's directory: hidden, unique per process and call (two writers,
/// threads or processes, never share a temporary), and short whatever the target's name, so
/// that only the target's own name meets the file system's limit.
std::filesystem::path temporary_for(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  const std::string name = ".ryushi-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)) + ".tmp";
  return path.parent_path() / name;
}

void fsync_file(const std::filesystem::path& tmp, const std::filesystem::path& path) {
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw Error("cannot write " + quoted(path) + ": fsync failed: " + reason);
  }
  ::close(fd);
}

/// Removes the temporary file unless released (after a successful rename).
struct TemporaryGuard {
  std::filesystem::path tmp;
  bool active = true;
  ~TemporaryGuard() {
    if (!active) return;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
  }
};

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           AtomicWriteOptions options) {
  if (path.filename().empty()) throw Error("cannot write " + quoted(path) + ": not a file name");
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
      throw Error("cannot write " + quoted(path) + ": directory " + quoted(dir) + " does not exist");
  }
  const std::filesystem::path tmp = temporary_for(path);
  TemporaryGuard guard{tmp};
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      guard.active = false;  // nothing was created
      throw Error("cannot write " + quoted(path) + ": cannot create " + quoted(tmp) + ": " +
                  std::strerror(errno));
    }
    try {
      write(out);
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error("cannot write " + quoted(path) + ": " + e.what());
    }
    errno = 0;
    out.flush();
    out.close();
    if (out.fail()) {
      const int err = errno;
      throw Error("cannot write " + quoted(path) + ": write failed" +
                  (err ? std::string(": ") + std::strerror(err) : std::string(" (disk full?)")));
    }
  }
  if (options.fsync) fsync_file(tmp, path);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error("cannot write " + quoted(path) + ": rename from " + quoted(tmp) + " failed: " +
                      ec.message());
  guard.active = false;
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text,
                           AtomicWriteOptions options) {
  write_file_atomically(
      path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); },
      options);
}

}  // namespace ryushi::io
