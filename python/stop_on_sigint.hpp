#pragma once
// Ctrl-C while the module runs or steps: Python's own SIGINT handler only
// sets a flag that the interpreter reads between bytecodes, which a run of
// minutes in C++ never reaches. While a StopOnSigint lives, SIGINT asks the
// stepping loops to stop instead (sim/core/stop_request.hpp, the request the
// command line's Ctrl-C makes), so a run ends at a whole step and keeps its
// folder as NAME.interrupted, as `crater run` does; the caller then raises
// KeyboardInterrupt. Python's handler is back when it goes.
#include <csignal>
#include <stdexcept>

namespace crater::python {

class StopOnSigint {
 public:
  StopOnSigint();  // clears any earlier stop request
  StopOnSigint(const StopOnSigint&) = delete;
  StopOnSigint& operator=(const StopOnSigint&) = delete;
  ~StopOnSigint();  // restores the previous handler and clears the request
  // Whether a stop was asked for while it lived.
  bool stopped() const;

 private:
  struct sigaction previous_ {};
  bool installed_ = false;
};

// A stop request ended a call that has no folder to keep (World.step,
// World.from_recipe): raised in Python as KeyboardInterrupt.
struct StopRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace crater::python
