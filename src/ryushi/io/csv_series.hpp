#pragma once
// CSV time series (probes): a header line of column names, then one row per append, every value
// in the shortest decimal that reads back to the same double (exact round trip).
//
// Durability: the whole text is kept in memory and the file is rewritten atomically (temporary
// file + rename, atomic_file.hpp) on every append. Appending in place could leave a half line
// when a run is killed or the disk fills mid-write; a rewrite never can, and the file is
// complete after each append. The cost is one write of the whole file per append: a probe row
// is ~100 bytes, so 10^4 rows are a 1 MB rewrite (well under a millisecond into the page
// cache); probes sampled every step of a very long run should use a sampling interval.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace ryushi::io {

class CsvSeries {
 public:
  /// Start a new series at `path` (replacing an old file; its directory must exist) and write
  /// the header. At least one column.
  CsvSeries(std::filesystem::path path, std::vector<std::string> columns);

  /// Append one row (exactly one value per column; an Error naming the file otherwise) and
  /// rewrite the file.
  void append(std::span<const double> row);
  void append(std::initializer_list<double> row) { append(std::span<const double>(row.begin(), row.size())); }

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::string text_;  ///< the file's full content
  std::size_t rows_ = 0;
};

/// A CSV field, quoted (RFC 4180) if it holds a comma, quote, or line break.
std::string csv_quote(const std::string& field);

}  // namespace ryushi::io
