#pragma once
// The case-file names of an option that the code holds as an enum: read once, when the case
// is read (TableReader::optional_enum), and written back for messages and the run summary.
//
//   const io::EnumNames<Surface>& surface_names() {
//     static const io::EnumNames<Surface> names = {{"springs", Surface::springs}, {"traction", Surface::traction}};
//     return names;
//   }
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ryushi::io {

template <class E>
using EnumNames = std::vector<std::pair<std::string, E>>;

/// The names, in table order (the choices an error lists).
template <class E>
std::vector<std::string> names_of(const EnumNames<E>& names) {
  std::vector<std::string> out;
  for (const auto& [name, value] : names) out.push_back(name);
  return out;
}

/// The name of `value`; std::logic_error if the table lacks it (a programming error).
template <class E>
const std::string& name_of(const EnumNames<E>& names, E value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  throw std::logic_error("enum value without a name");
}

/// The value named `name`, or nullptr.
template <class E>
const E* value_of(const EnumNames<E>& names, const std::string& name) {
  for (const auto& [n, v] : names)
    if (n == name) return &v;
  return nullptr;
}

}  // namespace ryushi::io
