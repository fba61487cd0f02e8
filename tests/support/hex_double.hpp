#pragma once
// A double as C's hexadecimal float ("%a"), which Python's float.fromhex
// reads back bit for bit: the references the VTK tests' scripts compare with.
#include <cstdio>
#include <string>

namespace crater::test {

inline std::string hex(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", v);
  return text;
}

}  // namespace crater::test
