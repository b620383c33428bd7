// The device backend against the CPU backend in 3-D (validation: longer than a unit test, and
// the sanitizer stage skips it). See test_device_backend.cpp for the comparison and tolerances.
#include <gtest/gtest.h>

#include "device_test_support.hpp"

using namespace froude;
using namespace froude::test;

// The 3-D dam break (DBC, artificial viscosity, Fourtakas, Symplectic) and a ymin mirror plane.
TEST(DeviceBackend3d, DamBreakAndMirrorMatchTheCpuBackend) {
  expect_equivalent("dam break 3-D", from_file("cases/dambreak-3d.yaml", {"dp=0.05"}));
  expect_equivalent("mirror ymin 3-D", from_text(R"(dimensions: 3
dp: 0.025
domain: {min: [0, 0, -0.1], max: [0.4, 0.2, 0.4]}
symmetry: [ymin]
geometry:
  - wall: {min: [0, -0.2, 0], max: [0.4, 0.2, 0.4], faces: [bottom, left, front], layers: 3}
  - fluid: {min: [0, -0.2, 0], max: [0.4, 0.2, 0.2]}
)"));
}
