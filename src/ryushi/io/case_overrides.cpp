#include "ryushi/io/case_overrides.hpp"

#include <fmt/format.h>

#include <cctype>
#include <string_view>

#include "ryushi/core/error.hpp"

namespace ryushi::io {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_bare_key(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

/// The TOML value of `text` (a copy without source position), or a bare string.
toml::table parse_value(std::string_view text, const std::string& override_text) {
  try {
    return toml::parse(std::string("value = ") + std::string(text) + "\n",
                       std::string_view("--set"));
  } catch (const toml::parse_error& e) {
    const char c = text.empty() ? '\0' : text.front();
    const bool looks_structured = c == '"' || c == '\'' || c == '[' || c == '{';
    if (text.empty() || looks_structured || text.find('\n') != std::string_view::npos)
      throw InputError(fmt::format("--set '{}': the value is not a valid TOML value ({})",
                                   override_text, e.description()));
    toml::table t;
    t.insert("value", std::string(text));
    return t;
  }
}

}  // namespace

std::vector<std::string> apply_overrides(toml::table& root,
                                         const std::vector<std::string>& overrides) {
  std::vector<std::string> keys;
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw InputError(fmt::format("--set '{}': expected KEY=VALUE, e.g. simulation.end_time=0.5", o));
    const std::string_view key = trim(std::string_view(o).substr(0, eq));
    const std::string_view value = trim(std::string_view(o).substr(eq + 1));
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
      const auto dot = key.find('.', start);
      parts.push_back(key.substr(start, dot == std::string_view::npos ? key.npos : dot - start));
      if (dot == std::string_view::npos) break;
      start = dot + 1;
    }
    for (const auto& p : parts)
      if (!is_bare_key(p))
        throw InputError(fmt::format(
            "--set '{}': key '{}' is not a dotted key of letters, digits, '_' and '-'", o, key));
    toml::table parsed = parse_value(value, o);
    toml::table* table = &root;
    std::string path;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      path += (i ? "." : "") + std::string(parts[i]);
      toml::node* next = table->get(parts[i]);
      if (!next) {
        table->insert(parts[i], toml::table{});
        next = table->get(parts[i]);
      }
      if (!next->is_table())
        throw InputError(fmt::format("--set '{}': '{}' is not a table, cannot set a key inside it",
                                     o, path));
      table = next->as_table();
    }
    // A copy: toml++ does not copy source positions, so the new node reads as "--set".
    const toml::node& v = *parsed.get("value");
    v.visit([&](const auto& n) { table->insert_or_assign(parts.back(), n); });
    keys.emplace_back(key);
  }
  return keys;
}

}  // namespace ryushi::io
