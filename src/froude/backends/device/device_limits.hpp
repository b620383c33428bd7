#pragma once
// What the device backend does not run yet, checked in this one place: the case reader (key
// 'backend'), the run loop (ranks) and Simulation all ask device_limit, so each limit has one
// message. Header-only, so the case reader needs nothing else of the backend.
#include <string>

namespace froude::device {

struct DeviceRequest {
  bool floating_bodies = false;
  bool open_boundaries = false;
  bool mdbc = false;
  int ranks = 1;
};

// Empty when the device backend runs such a run, else the message of the first limit it meets.
inline std::string device_limit(const DeviceRequest& r) {
  const char* what = r.floating_bodies   ? "floating bodies"
                     : r.open_boundaries ? "open boundaries"
                     : r.mdbc            ? "mDBC (physics.boundary: mdbc)"
                     : r.ranks > 1       ? "on several ranks"
                                         : nullptr;
  return what ? std::string("the device backend does not run ") + what + " yet" : std::string();
}

} // namespace froude::device
