#pragma once
// What a checkpoint keeps of a scheme or coupling beyond the store's fields (which hold every
// per-particle state): named arrays of numbers, its counters and running statistics
// (TimeScheme::checkpoint_state, case/checkpoint.hpp).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "ryushi/core/error.hpp"

namespace ryushi::scheme {

using SchemeState = std::map<std::string, std::vector<double>>;

/// Entry `key` of `state` with `count` numbers; Error naming the key if it is not there.
inline const std::vector<double>& state_entry(const SchemeState& state, const std::string& key, std::size_t count) {
  const auto it = state.find(key);
  if (it == state.end() || it->second.size() != count)
    throw Error("checkpoint: the scheme state has no entry '" + key + "' of " + std::to_string(count) + " numbers");
  return it->second;
}

}  // namespace ryushi::scheme
