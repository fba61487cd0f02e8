#pragma once
// Bit-for-bit equality, for the determinism tests (threads, vector units,
// resumed runs, frozen grains): == would call -0.0 and 0.0 equal and a NaN
// unequal to itself, and a rounding difference is exactly what they look for.
#include <cstring>
#include <vector>

namespace crater::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace crater::test
