#include "python/stop_on_sigint.hpp"

#include "sim/core/stop_request.hpp"

namespace crater::python {

namespace {
// Unlike the command line's handler, a second Ctrl-C does not kill the
// process: in a notebook that would take the kernel and its state with it.
extern "C" void request_stop_on_signal(int) { sim::request_stop(); }
}  // namespace

StopOnSigint::StopOnSigint() {
  sim::clear_stop_request();
  struct sigaction action {};
  action.sa_handler = request_stop_on_signal;
  sigemptyset(&action.sa_mask);
  installed_ = sigaction(SIGINT, &action, &previous_) == 0;
}

StopOnSigint::~StopOnSigint() {
  if (installed_) sigaction(SIGINT, &previous_, nullptr);
  sim::clear_stop_request();
}

bool StopOnSigint::stopped() const { return sim::stop_requested(); }

}  // namespace crater::python
