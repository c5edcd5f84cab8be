# yaml-language-server: $schema=../docs/schema/scene.schema.json
# A Stewart platform of six active wires (Example 2 of Sec. 4, Fig. 7(d)): 0 passive DOF,
# and an AFS of every twist. E = 68 GPa and G = 25 GPa as in the paper; the geometry is
# chosen here: base joints on a 40 mm circle in pairs 30 deg apart around 0, 120, 240 deg,
# stage joints on a 25 mm circle in pairs around 60, 180, 300 deg, 45 mm above the base.
name: Stewart platform of six wires (Fig. 7)
units: {length: mm, force: N, pressure: GPa}   # moduli of metal wires read best in GPa
materials:
  wire: {E: 68 GPa, G: 25 GPa}
stage:
  reference_point: [0, 0, 45]
  mesh: ../assets/wire-flexure/fig7-stage.stl             # built from its OpenSCAD source beside it (assets/build.sh)
ground: {mesh: ../assets/wire-flexure/fig7-base.stl}
constraints:
  - {name: wire1, from: [38.6370, -10.3528, 0.0000], to: [17.6777, -17.6777, 45.0000], diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
  - {name: wire2, from: [38.6370, 10.3528, 0.0000], to: [17.6777, 17.6777, 45.0000], diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
  - {name: wire3, from: [-10.3528, 38.6370, 0.0000], to: [6.4705, 24.1481, 45.0000], diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
  - {name: wire4, from: [-28.2843, 28.2843, 0.0000], to: [-24.1481, 6.4705, 45.0000], diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
  - {name: wire5, from: [-28.2843, -28.2843, 0.0000], to: [-24.1481, -6.4705, 45.0000], diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
  - {name: wire6, from: [-10.3528, -38.6370, 0.0000], to: [6.4705, -24.1481, 45.0000], diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
actuation:
  - {name: wire1 pulls with 1 N, constraint: wire1, force: 1 N}
views:
  # Fig. 7(d): six constraint lines, an exactly constrained Stewart platform.
  - name: fig7d-stewart
    show: [mechanism, constraint_space]
