#include "ryushi/io/run_summary.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ryushi/io/atomic_file.hpp"

namespace ryushi::io {

std::string json_quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
        else out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : "null"; }

namespace {
template <class Map, class Value>
std::string json_object(const Map& map, Value&& value) {
  if (map.empty()) return "{}";
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : map) {
    out += first ? "\n    " : ",\n    ";
    out += json_quote(k) + ": " + value(v);
    first = false;
  }
  return out + "\n  }";
}
}  // namespace

std::string to_json(const RunSummary& s) {
  std::string out = "{\n";
  out += "  \"status\": " + json_quote(s.status) + ",\n";
  out += "  \"case_file\": " + json_quote(s.case_file) + ",\n";
  out += "  \"case_name\": " + json_quote(s.case_name) + ",\n";
  out += "  \"version\": " + json_quote(s.version) + ",\n";
  out += "  \"wall_time_s\": " + json_number(s.wall_time_s) + ",\n";
  out += "  \"simulated_time\": " + json_number(s.simulated_time) + ",\n";
  out += fmt::format("  \"steps\": {},\n  \"particles\": {},\n", s.steps, s.particles);
  out += "  \"statistics\": " + json_object(s.statistics, [](double v) { return json_number(v); }) + ",\n";
  out += "  \"info\": " + json_object(s.info, [](const std::string& v) { return json_quote(v); }) + "\n";
  return out + "}\n";
}

void write_run_summary(const std::filesystem::path& path, const RunSummary& summary) {
  write_text_atomically(path, to_json(summary));
}

}  // namespace ryushi::io
