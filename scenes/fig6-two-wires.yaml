# yaml-language-server: $schema=../docs/schema/scene.schema.json
# Example 1 of Sec. 4 (Fig. 6): two parallel active wires synthesised for a rotation and
# a perpendicular translation. E = 68 GPa and G = 25 GPa as in the paper; the wires are
# 40 mm long, 0.8 mm in diameter and 30 mm apart (dimensions chosen here).
name: Two parallel wires (Fig. 6)
units: {length: mm, force: N, pressure: GPa}   # moduli of metal wires read best in GPa
parameters:
  s: 30 mm                                     # the wires' spacing
  h: 40 mm                                     # their length, base to stage
materials:
  wire: {E: 68 GPa, G: 25 GPa}
stage:
  reference_point: [0, 0, h]
  mesh: ../assets/wire-flexure/fig6-stage.stl             # built from its OpenSCAD source beside it (assets/build.sh)
ground: {mesh: ../assets/wire-flexure/fig6-base.stl}
defaults:
  wire: {diameter: 0.8, material: wire, mesh: ../assets/wire-flexure/wire.obj}
constraints:
  # wire1 at x = s/2, wire2 one spacing further along -x.
  - {name: "wire{i}", from: ["s / 2", 0, 0], to: ["s / 2", 0, h], pattern: {linear: {count: 2, step: ["-s", 0, 0]}}}
actuation:
  - {name: wire1 pulls with 0.5 N, constraint: wire1, force: 0.5 N}
views:
  # Fig. 6(b): the PFS of two parallel wires (4DOF Type 2).
  - name: fig6b-freedom-space
    show: [mechanism, freedom_space]
  # Fig. 6(e): the tuned system with its AFS half way down the wires.
  - name: fig6e-afs
    show: [mechanism, constraint_space, afs]
