#pragma once
// A shallow arch of three wires pushed down at its crown by a thin pusher wire: the large
// model's path from rest turns back at a limit point, 20.79 N of the pusher's force (an
// independent solver, displacement control). Used wherever a limit point is needed.

namespace testing {

inline constexpr const char* kShallowArch = R"(name: Shallow arch pushed down
units: {length: mm, force: N}
materials:
  aluminium: {E: 68 GPa, G: 25 GPa}
stage:
  reference_point: [0, 0, 10]
constraints:
  - {name: w1, from: [50, 0, 0], to: [2, 0, 10], diameter: 1, material: aluminium, active: false}
  - {name: w2, from: [-50, 0, 0], to: [-2, 0, 10], diameter: 1, material: aluminium, active: false}
  - {name: w3, from: [0, 50, 0], to: [0, 2, 10], diameter: 1, material: aluminium, active: false}
  - {name: pusher, from: [0, 0, 60], to: [0, 0, 10.5], diameter: 0.05, material: aluminium}
actuation:
  - {name: push 100 N, constraint: pusher, force: 100 N}
)";

}  // namespace testing
