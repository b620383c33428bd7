#pragma once
// What the device backend does not run yet, checked in this one place: the case reader (key
// 'backend'), the run loop (ranks) and Simulation all ask device_limit, so each limit has one
// message. Header-only, so the case reader needs nothing else of the backend.
#include <string>

namespace froude::device {

struct DeviceRequest {
  int ranks = 1;
};

// Empty when the device backend runs such a run, else the message of the first limit it meets.
// Floating bodies, open boundaries and mDBC run on it (the last two through the host copy).
inline std::string device_limit(const DeviceRequest& r) {
  if (r.ranks > 1) return "the device backend does not run on several ranks yet";
  return {};
}

} // namespace froude::device
