#include "ryushi/io/time_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>

#include "ryushi/core/error.hpp"

namespace ryushi::io {

TimeTable::TimeTable(std::vector<Real> times, std::vector<Real> values, std::string source, std::string what)
    : times_(std::move(times)), values_(std::move(values)), source_(std::move(source)), what_(std::move(what)) {
  if (times_.size() != values_.size())
    throw InputError(fmt::format("{}: {}: {} times but {} values", source_, what_, times_.size(), values_.size()));
  if (times_.size() < 2)
    throw InputError(fmt::format("{}: {}: needs at least two rows, got {}", source_, what_, times_.size()));
  for (std::size_t k = 0; k < times_.size(); ++k) {
    if (!std::isfinite(times_[k]) || !std::isfinite(values_[k]))
      throw InputError(fmt::format("{}: {}: row {} is not finite", source_, what_, k + 1));
    if (k > 0 && !(times_[k] > times_[k - 1]))
      throw InputError(fmt::format("{}: {}: times must strictly increase (row {}: t = {} s after {} s)", source_,
                                   what_, k + 1, times_[k], times_[k - 1]));
  }
}

std::size_t TimeTable::segment(Real t) const {
  const Real eps = 1e-12 * std::max<Real>(1, std::abs(times_.back()));
  if (!(t >= times_.front() - eps && t <= times_.back() + eps))
    throw DomainError(fmt::format("{}: {} covers [{}, {}] s, asked for t = {} s", source_, what_, times_.front(),
                                  times_.back(), t));
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times_.begin(), 1) - 1);
  return std::min(k, times_.size() - 2);
}

Real TimeTable::value(Real t) const {
  const std::size_t k = segment(t);
  const Real s = (t - times_[k]) / (times_[k + 1] - times_[k]);
  return values_[k] + s * (values_[k + 1] - values_[k]);
}

Real TimeTable::slope(Real t) const {
  const std::size_t k = segment(t);
  return (values_[k + 1] - values_[k]) / (times_[k + 1] - times_[k]);
}

Real TimeTable::max_slope() const {
  Real v = 0;
  for (std::size_t k = 0; k + 1 < times_.size(); ++k)
    v = std::max(v, std::abs((values_[k + 1] - values_[k]) / (times_[k + 1] - times_[k])));
  return v;
}

namespace {

/// The numbers of a row split at commas, semicolons and blanks; false if a token is not a number.
bool parse_row(const std::string& line, std::vector<Real>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ',' || line[i] == ';' || std::isspace(static_cast<unsigned char>(line[i])))) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ',' && line[j] != ';' && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    Real v = 0;
    const auto [end, ec] = std::from_chars(line.data() + i, line.data() + j, v);
    if (ec != std::errc() || end != line.data() + j) return false;
    out.push_back(v);
    i = j;
  }
  return true;
}

}  // namespace

TimeTable read_time_table(const std::string& path, const std::string& what, const std::string& columns) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the {}", path, what));
  std::vector<Real> times, values, row;
  std::string line;
  int number = 0;
  bool first_row = true;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r,;") == std::string::npos) continue;
    const bool numeric = parse_row(line, row);
    if (!numeric && first_row) {  // a header line
      first_row = false;
      continue;
    }
    first_row = false;
    if (!numeric || row.size() != 2)
      throw InputError(fmt::format("{}:{}: {}: expected two numbers {}, got '{}'", path, number, what, columns, line));
    if (!times.empty() && !(row[0] > times.back()))
      throw InputError(fmt::format("{}:{}: {}: times must strictly increase (t = {} s after {} s)", path, number, what,
                                   row[0], times.back()));
    times.push_back(row[0]);
    values.push_back(row[1]);
  }
  return TimeTable(std::move(times), std::move(values), path, what);
}

}  // namespace ryushi::io
