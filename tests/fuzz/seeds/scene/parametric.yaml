name: parametric seed
units: {length: mm, force: N}
parameters: {R: 25 mm, L: "2 * R", n: 3, d: "0.5 mm + 0 * R"}
materials: {steel: {E: 200 GPa, G: 80 GPa}}
defaults:
  wire: {diameter: d, material: steel}
constraints:
  - {name: "leg{i}", from: [R, 0, 0], to: ["R * cos(pi / n)", "R * sin(pi / n)", L], pattern: {polar: {count: n, axis: z, start: 0 deg}}}
  - {name: "row{i}", from: [0, 0, 0], to: [0, 0, "L / 2 + 1 mm"], diameter: "d * i", pattern: {linear: {count: 2, step: [1 mm, 0, 0]}, overrides: {2: {diameter: 0.7}}}}
views:
  - {name: v, markers: [{pattern: {polar: {count: 2}}, point: [R, 0, L]}]}
