#pragma once
// Reads one TOML table of a case file the same way everywhere: every key is asked for by name
// with its type and unit (required / optional with a default), values are converted to SI, and
// finish() reports any key nobody asked for, with a "did you mean" suggestion. Every error is
// an InputError "FILE:LINE: key 'a.b.c': what is wrong (expected ...)".
#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/enum_names.hpp"
#include "ryushi/io/units.hpp"

namespace ryushi::io {

/// What every reader of one case file shares: the file name and the keys set by --set.
struct TomlContext {
  std::string file;
  std::vector<std::string> overridden;  ///< dotted keys given by --set, in order

  /// Where `node` (at dotted `key`) came from: its file line, "--set" for a node an override
  /// made, else `fallback_line` (the enclosing table's).
  SourceRef ref(const std::string& key, const toml::node* node, int fallback_line) const;
};

/// The closest candidate to `word` if exactly one is close (edit distance <= 2, or 1 for short
/// words), else "".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// "a, b, c"
std::string join(const std::vector<std::string>& words, std::string_view sep = ", ");

class TableReader {
 public:
  /// `path` is the dotted key of `table` ("" for the document root).
  TableReader(const toml::table& table, std::string path, const TomlContext& context,
              int fallback_line = 0);

  const std::string& path() const { return path_; }
  std::string key_path(std::string_view key) const;
  const TomlContext& context() const { return *context_; }

  /// Whether `key` is present. Asking makes `key` an allowed key of this table.
  bool has(std::string_view key);
  /// The node of `key` (nullptr if absent), marked as used.
  const toml::node* node(std::string_view key);

  /// Plain values. T is std::string, int, bool or std::vector<std::string>.
  template <class T>
  T required(std::string_view key);
  template <class T>
  T optional(std::string_view key, T fallback);

  /// A string that must be one of `choices`.
  std::string required_choice(std::string_view key, const std::vector<std::string>& choices);
  std::string optional_choice(std::string_view key, const std::vector<std::string>& choices,
                              std::string fallback);

  /// A string that must be one of the names of `names`, as its enum value.
  template <class E>
  E optional_enum(std::string_view key, const EnumNames<E>& names, E fallback) {
    return *value_of(names, optional_choice(key, names_of(names), name_of(names, fallback)));
  }

  /// A string or an array of strings (at least one), each one of `choices`, no repeats.
  std::vector<std::string> optional_choice_list(std::string_view key, const std::vector<std::string>& choices,
                                                std::vector<std::string> fallback);

  /// A number in SI of dimension `dim`: a TOML number (SI) or a string "NUMBER UNIT".
  Real required_quantity(std::string_view key, const Dimension& dim);
  Real optional_quantity(std::string_view key, const Dimension& dim, Real fallback);

  /// An array of `n` quantities (each a number or a "NUMBER UNIT" string).
  Point required_vector(std::string_view key, const Dimension& dim, int n);
  Point optional_vector(std::string_view key, const Dimension& dim, int n, Point fallback);
  /// An array of arrays of `n` quantities (polygon vertices).
  std::vector<Point> required_vectors(std::string_view key, const Dimension& dim, int n);

  /// A sub-table (a [a.b] table or an inline table).
  TableReader required_table(std::string_view key);
  std::optional<TableReader> optional_table(std::string_view key);

  /// Every entry of this table that is itself a table, in file order (then by name), each
  /// marked as used. Entries that are not tables are an error ("expected [PATH.NAME] tables").
  std::vector<std::pair<std::string, TableReader>> sub_tables();

  /// Where `key` of this table is (its own line if present, else this table's line).
  SourceRef ref(std::string_view key) const;
  /// Where this table is.
  SourceRef ref() const;
  int line() const { return line_; }

  /// Throw InputError "WHERE: key 'PATH.KEY': message".
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  void check(bool ok, std::string_view key, const std::string& message) const {
    if (!ok) fail(key, message);
  }

  /// Throw for the first (in file order) key that was never asked for.
  void finish() const;
  /// The keys asked for so far, in order (every key this table allows).
  const std::vector<std::string>& asked_keys() const { return asked_; }

 private:
  const toml::node* lookup(std::string_view key) const;
  Real to_quantity(const toml::node& n, const std::string& key, const Dimension& dim) const;
  Point to_vector(const toml::node& n, const std::string& key, const Dimension& dim, int count) const;
  [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const;
  [[noreturn]] void fail_at(const toml::node* n, const std::string& key,
                            const std::string& message) const;

  const toml::table* table_;
  std::string path_;
  const TomlContext* context_;
  int line_ = 0;
  std::vector<std::string> asked_;
  std::set<std::string, std::less<>> used_;
};

template <>
std::string TableReader::required<std::string>(std::string_view key);
template <>
int TableReader::required<int>(std::string_view key);
template <>
bool TableReader::required<bool>(std::string_view key);
template <>
std::vector<std::string> TableReader::required<std::vector<std::string>>(std::string_view key);

/// "an integer", "a string", "a table", ... for messages.
std::string_view toml_type_name(const toml::node& n);

}  // namespace ryushi::io
