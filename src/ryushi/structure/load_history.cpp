#include "ryushi/structure/load_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ryushi/core/error.hpp"

namespace ryushi::structure {

LoadHistory LoadHistory::of(const io::BoundarySpec& b, Real end_time) {
  const auto where = [&](const std::string& key) {
    return fmt::format("{}:{}: key 'boundary.{}.{}'", b.source.file, b.source.line, b.name, key);
  };
  const auto option = [&](const std::string& key) {
    const auto it = b.options.find(key);
    return it == b.options.end() ? std::string() : it->second;
  };
  LoadHistory h;
  const std::string type = option("history").empty() ? "constant" : option("history");
  const bool has_ramp_time = b.values.count("ramp_time") > 0, has_file = !option("file").empty();
  if (type != "ramp" && has_ramp_time) throw InputError(where("ramp_time") + ": only for history = \"ramp\"");
  if (type != "table" && has_file) throw InputError(where("file") + ": only for history = \"table\"");
  if (type == "ramp") {
    h.type_ = Type::ramp;
    h.ramp_time_ = has_ramp_time ? b.values.at("ramp_time").at(0) : end_time;
    if (!(h.ramp_time_ > 0) || !std::isfinite(h.ramp_time_))
      throw InputError(fmt::format("{}: must be > 0 (got {}){}", where("ramp_time"), h.ramp_time_,
                                   has_ramp_time ? "" : ": the default is simulation.end_time"));
  } else if (type == "table") {
    h.type_ = Type::table;
    if (!has_file) throw InputError(where("file") + ": missing (required by history = \"table\"): a CSV of time, factor");
    h.file_ = option("file");
    try {
      h.table_ = io::read_time_table(h.file_, "load history table", "'time, factor' (s, -)");
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", where("file"), e.what()));
    }
    if (h.table_->first_time() > 0 || h.table_->last_time() < end_time)
      throw InputError(fmt::format("{}: the table covers [{}, {}] s, not [0, simulation.end_time = {}] s", where("file"),
                                   h.table_->first_time(), h.table_->last_time(), end_time));
  }
  return h;
}

Real LoadHistory::factor(Real t) const {
  switch (type_) {
    case Type::constant: return 1;
    case Type::ramp: return std::min<Real>(std::max<Real>(t, 0) / ramp_time_, 1);
    case Type::table: return table_->value(t);
  }
  return 1;
}

std::string LoadHistory::description() const {
  switch (type_) {
    case Type::constant: return "constant";
    case Type::ramp: return fmt::format("ramp {:.17g}", ramp_time_);
    case Type::table: return "table " + file_;
  }
  return "";
}

}  // namespace ryushi::structure
