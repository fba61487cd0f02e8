#pragma once
// Little-endian binary fields one after another, for files whose layout is a
// sequence of typed fields (checkpoints and the probes' states inside them).
// The reader checks every length against what is left, so a crafted count
// fails with the field's name instead of reading past the end.
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace crater::sim {

static_assert(std::endian::native == std::endian::little, "byte streams assume a little-endian host");

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  // A count, then the elements.
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s.data(), s.size());
  }
  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

// Thrown with the reader's name (if it has one), the field and the offset.
struct ByteStreamError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string name) : bytes_(bytes), name_(std::move(name)) {}
  template <class T>
  T get(const char* field) {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value, field), sizeof value);
    return value;
  }
  template <class T>
  std::vector<T> get_vector(const char* field) {
    const auto n = get<std::uint64_t>(field);
    if (n > left() / sizeof(T)) fail(field, std::to_string(n) + " elements of " + std::to_string(sizeof(T)) + " bytes");
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(v.data(), take(v.size() * sizeof(T), field), v.size() * sizeof(T));
    return v;
  }
  std::string get_string(const char* field) {
    const auto n = get<std::uint64_t>(field);
    if (n > left()) fail(field, std::to_string(n) + " bytes");
    return std::string(take(static_cast<std::size_t>(n), field), static_cast<std::size_t>(n));
  }
  std::size_t left() const { return bytes_.size() - at_; }
  // Everything read: a field left over means the layout is not the one expected.
  void expect_end(const char* what) const {
    if (left() != 0)
      throw ByteStreamError(prefix() + std::to_string(left()) + " bytes left after " + what +
                            " (a different layout, or corrupted)");
  }

 private:
  const char* take(std::size_t n, const char* field) {
    if (n > left()) fail(field, std::to_string(n) + " bytes");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] void fail(const char* field, const std::string& wanted) const {
    throw ByteStreamError(prefix() + "truncated or corrupted: '" + field + "' at byte " + std::to_string(at_) +
                          " wants " + wanted + ", " + std::to_string(left()) + " are left");
  }
  std::string prefix() const { return name_.empty() ? std::string() : name_ + ": "; }
  std::string_view bytes_;
  std::string name_;
  std::size_t at_ = 0;
};

}  // namespace crater::sim
