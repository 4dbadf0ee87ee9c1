#pragma once
// Little binary records for checkpoints: numbers as their bytes (this machine's, little-endian
// on every platform ryushi builds for), strings and byte blocks with their length first. The
// reader checks every length against what is left, so a truncated or corrupt file is an Error
// naming it, never a read past the end.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ryushi/core/error.hpp"

namespace ryushi::io {

class BinaryWriter {
 public:
  template <class T>
  requires std::is_arithmetic_v<T>
  void put(T value) {
    const auto* p = reinterpret_cast<const char*>(&value);
    out_.append(p, sizeof(T));
  }
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    out_.append(s.data(), s.size());
  }
  void put_bytes(const void* data, std::size_t n) {
    put<std::uint64_t>(n);
    out_.append(static_cast<const char*>(data), n);
  }
  void put_doubles(const std::vector<double>& v) { put_bytes(v.data(), v.size() * sizeof(double)); }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class BinaryReader {
 public:
  /// `what` names the file in errors.
  BinaryReader(std::string_view bytes, std::string what) : in_(bytes), what_(std::move(what)) {}
  template <class T>
  requires std::is_arithmetic_v<T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  std::string get_string() {
    const auto n = length();
    return std::string(take(n), n);
  }
  std::vector<unsigned char> get_bytes() {
    const auto n = length();
    const char* p = take(n);
    return std::vector<unsigned char>(p, p + n);
  }
  std::vector<double> get_doubles() {
    const auto n = length();
    if (n % sizeof(double) != 0) fail("a block of numbers has a length that is not a multiple of 8");
    std::vector<double> v(n / sizeof(double));
    std::memcpy(v.data(), take(n), n);
    return v;
  }
  std::size_t left() const { return in_.size() - at_; }
  [[noreturn]] void fail(const std::string& why) const { throw InputError(what_ + ": " + why); }

 private:
  std::size_t length() {
    const auto n = get<std::uint64_t>();
    if (n > left()) fail("truncated or corrupt (a length of " + std::to_string(n) + " bytes, " + std::to_string(left()) + " left)");
    return static_cast<std::size_t>(n);
  }
  const char* take(std::size_t n) {
    if (n > left()) fail("truncated or corrupt (needs " + std::to_string(n) + " more bytes, " + std::to_string(left()) + " left)");
    const char* p = in_.data() + at_;
    at_ += n;
    return p;
  }
  std::string_view in_;
  std::size_t at_ = 0;
  std::string what_;
};

/// FNV-1a 64 of `bytes`: the checksum that closes a record.
inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace ryushi::io
