# yaml-language-server: $schema=../docs/schema/scene.schema.json
# A Stewart platform of six active wires (Example 2 of Sec. 4, Fig. 7(d)): 0 passive DOF,
# and an AFS of every twist. E = 68 GPa and G = 25 GPa as in the paper; the geometry is
# chosen here: base joints on a 40 mm circle in pairs 30 deg apart around 0, 120, 240 deg,
# stage joints on a 25 mm circle in pairs around 60, 180, 300 deg, 45 mm above the base.
# Written as one pair of wires repeated three times round z (docs/scene-files.md, Patterns).
name: Stewart platform of six wires (Fig. 7)
units: {length: mm, force: N, pressure: GPa}   # moduli of metal wires read best in GPa
parameters:
  base: 40 mm                                  # radius of the base joints' circle
  top: 25 mm                                   # radius of the stage joints' circle
  height: 45 mm
materials:
  wire: {E: 68 GPa, G: 25 GPa}
stage:
  reference_point: [0, 0, height]
  mesh: ../assets/wire-flexure/fig7-stage.stl             # built from its OpenSCAD source beside it (assets/build.sh)
ground: {mesh: ../assets/wire-flexure/fig7-base.stl}
defaults:
  wire: {diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
constraints:
  # wire1 and wire2 15 deg either side of +x at the base and 45 deg at the stage; wires 3-4
  # and 5-6 the same pair turned by 120 and 240 deg.
  - pattern: {polar: {count: 3, axis: z}}
    entries:
      - {name: "wire{2 * i - 1}", from: ["base * cos(-15 deg)", "base * sin(-15 deg)", 0], to: ["top * cos(-45 deg)", "top * sin(-45 deg)", height]}
      - {name: "wire{2 * i}", from: ["base * cos(15 deg)", "base * sin(15 deg)", 0], to: ["top * cos(45 deg)", "top * sin(45 deg)", height]}
actuation:
  - {name: wire1 pulls with 1 N, constraint: wire1, force: 1 N}
views:
  # Fig. 7(d): six constraint lines, an exactly constrained Stewart platform.
  - name: fig7d-stewart
    show: [mechanism, constraint_space]
