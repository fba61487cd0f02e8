#pragma once
// The one error type of render/: a frame, PNG, chart or movie that cannot be
// made. Messages name the file (or the setting) and the reason.
#include <stdexcept>

namespace crater::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace crater::render
