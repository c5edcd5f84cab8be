# Desired motions of Example 1 (Sec. 4.1, Fig. 6(a)): a rotation and a perpendicular
# translation. `factstudio synthesize --motions scenes/motions/example1.yaml -o robot.yaml`
units: {length: mm}
motions:
  - {name: tilt about x, rotation: {axis: [1, 0, 0], point: [0, 0, 25]}}
  - {name: lift along z, translation: [0, 0, 1]}
