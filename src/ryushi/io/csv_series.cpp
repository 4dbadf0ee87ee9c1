#include "ryushi/io/csv_series.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iterator>
#include <utility>

#include "ryushi/core/error.hpp"
#include "ryushi/io/atomic_file.hpp"

namespace ryushi::io {

std::string csv_quote(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

namespace {

std::string system_error_text(int error) { return std::strerror(error); }

/// The header row: the column names, quoted where needed, and a newline.
std::string header_line(const std::vector<std::string>& columns) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) header += ',';
    header += csv_quote(columns[c]);
  }
  return header + '\n';
}

}  // namespace

CsvSeries::CsvSeries(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  if (columns_.empty()) throw Error("CSV series '" + path_.string() + "': no columns");
  const std::string header = header_line(columns_);
  write_text_atomically(path_, header);
  open_file();
  bytes_ = header.size();
}

CsvSeries::CsvSeries(std::filesystem::path path, std::vector<std::string> columns, std::size_t rows,
                     std::size_t bytes)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string header = header_line(columns_);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  if (ec || size < bytes || bytes < header.size())
    throw Error("CSV series '" + path_.string() + "': cannot go on from " + std::to_string(rows) + " rows (" +
                std::to_string(bytes) + " bytes): the file is missing or shorter");
  open_file();
  std::string head(header.size(), '\0');
  if (::pread(fd_, head.data(), head.size(), 0) != static_cast<ssize_t>(head.size()) || head != header)
    throw Error("CSV series '" + path_.string() + "': its header is not the probe's columns");
  if (::ftruncate(fd_, static_cast<off_t>(bytes)) != 0)
    throw Error("CSV series '" + path_.string() + "': cannot cut it back: " + system_error_text(errno));
  bytes_ = bytes;
  rows_ = rows;
}

CsvSeries::CsvSeries(CsvSeries&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      fd_(std::exchange(other.fd_, -1)),
      device_(other.device_),
      inode_(other.inode_),
      bytes_(other.bytes_),
      rows_(other.rows_) {}

CsvSeries& CsvSeries::operator=(CsvSeries&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    columns_ = std::move(other.columns_);
    fd_ = std::exchange(other.fd_, -1);
    device_ = other.device_;
    inode_ = other.inode_;
    bytes_ = other.bytes_;
    rows_ = other.rows_;
  }
  return *this;
}

CsvSeries::~CsvSeries() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvSeries::open_file() {
  const int fd = ::open(path_.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw Error("CSV series '" + path_.string() + "': cannot open for appending: " + system_error_text(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw Error("CSV series '" + path_.string() + "': " + system_error_text(e));
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
  device_ = static_cast<unsigned long>(st.st_dev);
  inode_ = static_cast<unsigned long>(st.st_ino);
}

bool CsvSeries::file_is_ours() const {
  struct stat st {};
  return ::stat(path_.c_str(), &st) == 0 && static_cast<unsigned long>(st.st_dev) == device_ &&
         static_cast<unsigned long>(st.st_ino) == inode_;
}

void CsvSeries::recreate_file() {
  std::string text(bytes_, '\0');
  std::size_t done = 0;
  while (done < bytes_) {
    const ssize_t got = ::pread(fd_, text.data() + done, bytes_ - done, static_cast<off_t>(done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0)
      throw Error("CSV series '" + path_.string() + "': the file was removed and its rows cannot be read back");
    done += static_cast<std::size_t>(got);
  }
  write_text_atomically(path_, text);
  open_file();
}

void CsvSeries::append(std::span<const double> row) {
  if (row.size() != columns_.size())
    throw Error(fmt::format("CSV series '{}': a row of {} values for {} columns", path_.string(), row.size(),
                            columns_.size()));
  if (fd_ < 0) throw Error("CSV series '" + path_.string() + "': moved from");
  line_.clear();
  for (std::size_t c = 0; c < row.size(); ++c) fmt::format_to(std::back_inserter(line_), "{}{}", c ? "," : "", row[c]);
  line_ += '\n';
  if (!file_is_ours()) recreate_file();  // throws with the file and the series unchanged
  std::size_t done = 0;
  while (done < line_.size()) {
    const ssize_t wrote = ::write(fd_, line_.data() + done, line_.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      const int e = wrote < 0 ? errno : ENOSPC;
      // Cut a partly written row off again: the file ends after the last complete row.
      const bool cut = done == 0 || ::ftruncate(fd_, static_cast<off_t>(bytes_)) == 0;
      throw Error(fmt::format("CSV series '{}': cannot append row {}: {}{}", path_.string(), rows_ + 1,
                              system_error_text(e), cut ? "" : " (and the partial row could not be removed)"));
    }
    done += static_cast<std::size_t>(wrote);
  }
  bytes_ += line_.size();
  ++rows_;
}

}  // namespace ryushi::io
