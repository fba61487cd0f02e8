#pragma once
// The entries of the registry (kind.hpp), one file each.
#include "workbench/runs/kind.hpp"

namespace crater::runs::kinds {
extern const Kind bed;               // bed.cpp
extern const Kind impact;            // impact.cpp
extern const Kind poncelet;          // poncelet.cpp
extern const Kind crosscheck;        // crosscheck.cpp
extern const Kind box2d_crosscheck;  // box2d_crosscheck.cpp
}  // namespace crater::runs::kinds
