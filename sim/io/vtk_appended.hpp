#pragma once
// The raw appended block of a VTK XML file (.vtp, .vti): each array's bytes
// after a UInt64 byte count, little-endian, as ParaView reads them.
#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace crater::sim {

// The appended arrays: each add() gives the array's XML element (with its
// offset into the appended block) and keeps a view of its values, which
// must live until append_to copies every array, once, into the file's one
// buffer (a capture is megabytes: copying it twice costs more than writing it).
class AppendedArrays {
 public:
  template <class T>
  std::string add(const std::string& name, int components, const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::string element =
        fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
                    type_name<T>(), name, components, size_);
    const std::uint64_t bytes = values.size() * sizeof(T);
    views_.push_back({reinterpret_cast<const char*>(values.data()), bytes});
    size_ += sizeof bytes + bytes;
    return element;
  }
  std::size_t size() const { return size_; }
  // Each array's byte count (UInt64) and bytes.
  void append_to(std::string& out) const {
    for (const auto& [data, bytes] : views_) {
      out.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
      if (bytes > 0) out.append(data, bytes);
    }
  }

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, double>) return "Float64";
    if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
    if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
    if constexpr (std::is_same_v<T, std::uint32_t>) return "UInt32";
    if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
  }
  std::vector<std::pair<const char*, std::uint64_t>> views_;
  std::size_t size_ = 0;
};

}  // namespace crater::sim
