#pragma once
// CSV time series (probes): a header line of column names, then one row per append, every value
// in the shortest decimal that reads back to the same double (exact round trip).
//
// Cost and durability: the header is written atomically (temporary file + rename,
// atomic_file.hpp); the series then keeps the file open in append mode and writes each row with
// one write(2) of the whole line, so an append costs O(row), not O(file) (the old rewrite of the
// whole file per row made a long probe series quadratic: 0.3-1 ms a row at 10^4 rows). Rows go
// straight to the kernel (no user-space buffer), so a killed process leaves every appended row
// in the file, complete. A short write (disk full) is cut back (ftruncate) to the last complete
// row and reported as an Error, so the file never ends in a half line. (A power loss is another
// matter: no fsync, as for every file ryushi writes.)
//
// If the file is removed or replaced behind the series' back (another process, a cleaned
// output folder), the next append writes the whole series again, atomically, at `path` (the
// rows are read back from the still-open old file), and goes on appending there.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace ryushi::io {

class CsvSeries {
 public:
  /// Start a new series at `path` (replacing an old file; its directory must exist) and write
  /// the header. At least one column.
  CsvSeries(std::filesystem::path path, std::vector<std::string> columns);
  /// Go on with the series at `path` from its first `rows` rows, `bytes` long with the header
  /// (a restarted run): the file is cut back to them. Error naming the file if it is shorter or
  /// its header is not `columns`'.
  CsvSeries(std::filesystem::path path, std::vector<std::string> columns, std::size_t rows, std::size_t bytes);
  /// Bytes of the header and complete rows written so far.
  std::size_t bytes() const { return bytes_; }
  CsvSeries(CsvSeries&& other) noexcept;
  CsvSeries& operator=(CsvSeries&& other) noexcept;
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
  ~CsvSeries();

  /// Append one row (exactly one value per column; an Error naming the file otherwise). On an
  /// Error (wrong length, disk full, the file could not be recreated) the file and rows() are
  /// left as they were before the call.
  void append(std::span<const double> row);
  void append(std::initializer_list<double> row) { append(std::span<const double>(row.begin(), row.size())); }

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }

 private:
  void open_file();         ///< open path_ for appending (fd_), remember its inode
  bool file_is_ours() const;  ///< path_ still names the open file
  void recreate_file();     ///< write the open file's content atomically to path_, reopen

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  int fd_ = -1;              ///< the series' file, O_RDWR | O_APPEND
  unsigned long device_ = 0;  ///< st_dev, st_ino of fd_
  unsigned long inode_ = 0;
  std::size_t bytes_ = 0;    ///< bytes of complete rows (and header) in the file
  std::size_t rows_ = 0;
  std::string line_;         ///< scratch buffer of one row
};

/// A CSV field, quoted (RFC 4180) if it holds a comma, quote, or line break.
std::string csv_quote(const std::string& field);

}  // namespace ryushi::io
