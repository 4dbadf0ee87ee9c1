#include "ryushi/io/toml_table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "ryushi/core/error.hpp"

namespace ryushi::io {

namespace {

bool starts_with_path(std::string_view key, std::string_view prefix) {
  return key.size() > prefix.size() && key.substr(0, prefix.size()) == prefix &&
         (key[prefix.size()] == '.' || key[prefix.size()] == '[');
}

/// Optimal string alignment distance (Levenshtein with adjacent transpositions).
int edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string quantity_hint(const Dimension& dim) {
  if (dim == dims::none) return "a number";
  return fmt::format("a number in SI ({}) or a string \"NUMBER UNIT\"", to_string(dim));
}

}  // namespace

std::string_view toml_type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  const int limit = word.size() <= 3 ? 1 : 2;
  int best = limit + 1;
  std::string found;
  bool tie = false;
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best) {
      best = d;
      found = c;
      tie = false;
    } else if (d == best && c != found) {
      tie = true;
    }
  }
  return (best <= limit && !tie) ? found : std::string();
}

std::string join(const std::vector<std::string>& words, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += sep;
    out += words[i];
  }
  return out;
}

SourceRef TomlContext::ref(const std::string& key, const toml::node* node,
                           int fallback_line) const {
  if (node && node->source().begin.line > 0)
    return SourceRef{file, static_cast<int>(node->source().begin.line), key};
  for (const auto& o : overridden)
    if (key == o || starts_with_path(key, o) || (node && starts_with_path(o, key)))
      return SourceRef{"--set", 0, key};
  return SourceRef{file, fallback_line, key};
}

TableReader::TableReader(const toml::table& table, std::string path, const TomlContext& context,
                         int fallback_line)
    : table_(&table), path_(std::move(path)), context_(&context) {
  const int own = static_cast<int>(table.source().begin.line);
  line_ = own > 0 ? own : fallback_line;
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

const toml::node* TableReader::lookup(std::string_view key) const { return table_->get(key); }

bool TableReader::has(std::string_view key) {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.emplace_back(key);
  return lookup(key) != nullptr;
}

const toml::node* TableReader::node(std::string_view key) {
  has(key);
  used_.emplace(key);
  return lookup(key);
}

SourceRef TableReader::ref(std::string_view key) const {
  if (const toml::node* n = lookup(key)) return context_->ref(key_path(key), n, line_);
  SourceRef r = ref();  // an absent key is where its table is (which --set may have made)
  r.key = key_path(key);
  return r;
}

SourceRef TableReader::ref() const {
  return context_->ref(path_, table_, line_);
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}", ref(key).where(), message));
}

void TableReader::fail_at(const toml::node* n, const std::string& key,
                          const std::string& message) const {
  throw InputError(fmt::format("{}: {}", context_->ref(key, n, line_).where(), message));
}

template <>
std::string TableReader::required<std::string>(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "a string");
  if (!n->is_string())
    fail(key, fmt::format("is {}, expected a string", toml_type_name(*n)));
  return std::string(n->as_string()->get());
}

template <>
int TableReader::required<int>(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "an integer");
  if (!n->is_integer())
    fail(key, fmt::format("is {}, expected an integer", toml_type_name(*n)));
  const std::int64_t v = n->as_integer()->get();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(key, fmt::format("{} is out of range (expected a 32-bit integer)", v));
  return static_cast<int>(v);
}

template <>
bool TableReader::required<bool>(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "true or false");
  if (!n->is_boolean())
    fail(key, fmt::format("is {}, expected true or false", toml_type_name(*n)));
  return n->as_boolean()->get();
}

template <>
std::vector<std::string> TableReader::required<std::vector<std::string>>(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "an array of strings");
  if (!n->is_array())
    fail(key, fmt::format("is {}, expected an array of strings", toml_type_name(*n)));
  std::vector<std::string> out;
  for (const auto& e : *n->as_array()) {
    if (!e.is_string())
      fail_at(&e, key_path(key),
              fmt::format("element {} is {}, expected a string", out.size(), toml_type_name(e)));
    out.emplace_back(e.as_string()->get());
  }
  return out;
}

template <class T>
T TableReader::optional(std::string_view key, T fallback) {
  if (!has(key)) {
    used_.emplace(key);
    return fallback;
  }
  return required<T>(key);
}

template std::string TableReader::optional<std::string>(std::string_view, std::string);
template int TableReader::optional<int>(std::string_view, int);
template bool TableReader::optional<bool>(std::string_view, bool);
template std::vector<std::string> TableReader::optional<std::vector<std::string>>(
    std::string_view, std::vector<std::string>);

std::string TableReader::required_choice(std::string_view key,
                                         const std::vector<std::string>& choices) {
  if (!has(key)) {
    used_.emplace(key);
    fail_missing(key, fmt::format("one of {}", join(choices)));
  }
  std::string v = required<std::string>(key);
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    const std::string near = closest_match(v, choices);
    fail(key, fmt::format("'{}' is not allowed (expected one of {}){}", v, join(choices),
                          near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
  }
  return v;
}

std::string TableReader::optional_choice(std::string_view key,
                                         const std::vector<std::string>& choices,
                                         std::string fallback) {
  if (!has(key)) {
    used_.emplace(key);
    return fallback;
  }
  return required_choice(key, choices);
}

std::vector<std::string> TableReader::optional_choice_list(std::string_view key,
                                                          const std::vector<std::string>& choices,
                                                          std::vector<std::string> fallback) {
  const toml::node* n = node(key);
  if (!n) return fallback;
  std::vector<std::string> out;
  if (n->is_string()) {
    out.push_back(required_choice(key, choices));
    return out;
  }
  if (!n->is_array())
    fail(key, fmt::format("is {}, expected a string or an array of strings (one of {})", toml_type_name(*n),
                          join(choices)));
  for (const auto& e : *n->as_array()) {
    if (!e.is_string())
      fail_at(&e, key_path(key), fmt::format("element {} is {}, expected a string", out.size(), toml_type_name(e)));
    const std::string v = e.as_string()->get();
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      const std::string near = closest_match(v, choices);
      fail_at(&e, key_path(key), fmt::format("'{}' is not allowed (expected one of {}){}", v, join(choices),
                                             near.empty() ? "" : fmt::format("; did you mean '{}'?", near)));
    }
    if (std::find(out.begin(), out.end(), v) != out.end()) fail_at(&e, key_path(key), fmt::format("'{}' is given twice", v));
    out.push_back(v);
  }
  if (out.empty()) fail(key, fmt::format("is an empty array, expected at least one of {}", join(choices)));
  return out;
}

Real TableReader::to_quantity(const toml::node& n, const std::string& key,
                              const Dimension& dim) const {
  if (n.is_integer()) return static_cast<Real>(n.as_integer()->get());
  if (n.is_floating_point()) {
    const double v = n.as_floating_point()->get();
    if (!std::isfinite(v)) fail_at(&n, key, fmt::format("{} is not finite", v));
    return v;
  }
  if (n.is_string()) {
    try {
      return parse_quantity_si(n.as_string()->get(), dim);
    } catch (const InputError& e) {
      fail_at(&n, key, fmt::format("{} (expected {})", e.what(), quantity_hint(dim)));
    }
  }
  fail_at(&n, key, fmt::format("is {}, expected {}", toml_type_name(n), quantity_hint(dim)));
}

Point TableReader::to_vector(const toml::node& n, const std::string& key, const Dimension& dim,
                             int count) const {
  if (!n.is_array())
    fail_at(&n, key, fmt::format("is {}, expected an array of {} components, each {}",
                                 toml_type_name(n), count, quantity_hint(dim)));
  const toml::array& a = *n.as_array();
  if (static_cast<int>(a.size()) != count)
    fail_at(&n, key, fmt::format("has {} components, expected {} (the dimension)", a.size(),
                                 count));
  Point p;
  for (const auto& e : a) p.push_back(to_quantity(e, key, dim));
  return p;
}

Real TableReader::required_quantity(std::string_view key, const Dimension& dim) {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, fmt::format("{}", quantity_hint(dim)));
  return to_quantity(*n, key_path(key), dim);
}

Real TableReader::optional_quantity(std::string_view key, const Dimension& dim, Real fallback) {
  const toml::node* n = node(key);
  return n ? to_quantity(*n, key_path(key), dim) : fallback;
}

Point TableReader::required_vector(std::string_view key, const Dimension& dim, int n) {
  const toml::node* v = node(key);
  if (!v)
    fail_missing(key, fmt::format("an array of {} components, each {}",
                          n, quantity_hint(dim)));
  return to_vector(*v, key_path(key), dim, n);
}

Point TableReader::optional_vector(std::string_view key, const Dimension& dim, int n,
                                   Point fallback) {
  const toml::node* v = node(key);
  return v ? to_vector(*v, key_path(key), dim, n) : fallback;
}

std::vector<Point> TableReader::required_vectors(std::string_view key, const Dimension& dim,
                                                 int n) {
  const toml::node* v = node(key);
  if (!v) fail_missing(key, "an array of points");
  if (!v->is_array())
    fail(key, fmt::format("is {}, expected an array of points", toml_type_name(*v)));
  std::vector<Point> out;
  for (const auto& e : *v->as_array()) out.push_back(to_vector(e, key_path(key), dim, n));
  return out;
}

TableReader TableReader::required_table(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, "a table");
  if (!n->is_table()) fail(key, fmt::format("is {}, expected a table", toml_type_name(*n)));
  return TableReader(*n->as_table(), key_path(key), *context_, line_);
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
  if (!has(key)) {
    used_.emplace(key);
    return std::nullopt;
  }
  return required_table(key);
}

std::vector<std::pair<std::string, TableReader>> TableReader::sub_tables() {
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (const auto& [k, v] : *table_) entries.emplace_back(std::string(k.str()), &v);
  auto line_of = [](const toml::node* n) {
    const auto l = n->source().begin.line;
    return l > 0 ? l : std::numeric_limits<toml::source_index>::max();
  };
  std::stable_sort(entries.begin(), entries.end(),
                   [&](const auto& a, const auto& b) { return line_of(a.second) < line_of(b.second); });
  std::vector<std::pair<std::string, TableReader>> out;
  for (const auto& [name, n] : entries) {
    used_.emplace(name);
    if (!n->is_table())
      fail(name, fmt::format("is {}, expected a table [{}]", toml_type_name(*n),
                             key_path(name)));
    out.emplace_back(name, TableReader(*n->as_table(), key_path(name), *context_, line_));
  }
  return out;
}

void TableReader::fail_missing(std::string_view key, const std::string& expected) const {
  // A missing key is often a misspelt one: point at the typo instead.
  std::vector<std::string> unknown;
  for (const auto& [k, v] : *table_)
    if (!used_.count(k.str()) && std::find(asked_.begin(), asked_.end(), k.str()) == asked_.end())
      unknown.emplace_back(k.str());
  const std::string near = closest_match(key, unknown);
  if (!near.empty())
    fail(near, fmt::format("unknown key (did you mean '{}'? it is required: {})", key, expected));
  fail(key, fmt::format("missing required key (expected {})", expected));
}

void TableReader::finish() const {
  const toml::key* first = nullptr;
  for (const auto& [k, v] : *table_) {
    if (used_.count(k.str())) continue;
    if (!first || (k.source().begin.line > 0 && k.source().begin.line < first->source().begin.line))
      first = &k;
  }
  if (!first) return;
  const std::string name(first->str());
  const std::string near = closest_match(name, asked_);
  std::vector<std::string> allowed = asked_;
  std::sort(allowed.begin(), allowed.end());
  fail(name, near.empty() ? fmt::format("unknown key (allowed here: {})",
                                        allowed.empty() ? "none" : join(allowed))
                          : fmt::format("unknown key (did you mean '{}'?)", near));
}

}  // namespace ryushi::io
