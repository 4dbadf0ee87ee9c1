#include "ryushi/io/csv_series.hpp"

#include <fmt/format.h>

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

CsvSeries::CsvSeries(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  if (columns_.empty()) throw Error("CSV series '" + path_.string() + "': no columns");
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c) text_ += ',';
    text_ += csv_quote(columns_[c]);
  }
  text_ += '\n';
  write_text_atomically(path_, text_);
}

void CsvSeries::append(std::span<const double> row) {
  if (row.size() != columns_.size())
    throw Error(fmt::format("CSV series '{}': a row of {} values for {} columns", path_.string(), row.size(),
                            columns_.size()));
  const std::size_t old_size = text_.size();
  for (std::size_t c = 0; c < row.size(); ++c) fmt::format_to(std::back_inserter(text_), "{}{}", c ? "," : "", row[c]);
  text_ += '\n';
  try {
    write_text_atomically(path_, text_);
  } catch (...) {
    text_.resize(old_size);  // the file still holds the old rows; keep memory in step with it
    throw;
  }
  ++rows_;
}

}  // namespace ryushi::io
