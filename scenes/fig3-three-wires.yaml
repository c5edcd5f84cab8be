# yaml-language-server: $schema=../docs/schema/scene.schema.json
# Three parallel wire flexures (Figs. 3, 4 and 5): the paper's planar-motion stage.
# The paper gives E = 68 GPa and G = 25 GPa; its dimensions are only in Fig. 4, so this
# scene chooses its own: wires 50 mm long and 1 mm in diameter, standing vertically on a
# circle of radius 25 mm at 0, 120 and 240 deg (an equilateral layout, as drawn).
name: Three parallel wires (Figs. 3-5)
units: {length: mm, force: N, pressure: GPa}   # moduli of metal wires read best in GPa
parameters:
  r: 25 mm                                     # the circle the wires stand on
  h: 50 mm                                     # their length, base to stage
materials:
  wire: {E: 68 GPa, G: 25 GPa}
stage:
  reference_point: [0, 0, h]
  mesh: ../assets/wire-flexure/fig3-stage.stl             # built from its OpenSCAD source beside it (assets/build.sh)
ground: {mesh: ../assets/wire-flexure/fig3-base.stl}
defaults:
  wire: {diameter: 1, material: wire, mesh: ../assets/wire-flexure/wire.obj}
constraints:
  # wire1 on +x, wire2 and wire3 turned by 120 and 240 deg about z.
  - {name: "wire{i}", from: [r, 0, 0], to: [r, 0, h], pattern: {polar: {count: 3, axis: z}}}
actuation:
  - {name: wire1 pulls with 1 N (Fig. 5a), constraint: wire1, force: 1 N}
views:
  # Fig. 3(b): the freedom space (box of parallel rotation lines, disk of translations).
  - name: fig3b-freedom-space
    camera: {position: [125, -195, 120], look_at: [0, 0, 25], fov: 30 deg}
    extent: {min: [-45, -45, -15], max: [45, 45, 65]}
    show: [mechanism, freedom_space]
  # Fig. 3(c): the wires lie in the constraint space (blue constraint lines).
  - name: fig3c-constraints
    camera: {position: [125, -195, 120], look_at: [0, 0, 25], fov: 30 deg}
    extent: {min: [-45, -45, -15], max: [45, 45, 65]}
    show: [mechanism, constraint_space]
  # Fig. 5(a): wire (1) pulls; the stage turns about a line half way down wires (2), (3).
  - name: fig5a-wire1
    camera: {position: [125, -195, 120], look_at: [0, 0, 25], fov: 30 deg}
    extent: {min: [-45, -45, -15], max: [45, 45, 65]}
    show: [mechanism]
    motions: [wire1 pulls with 1 N (Fig. 5a)]
  # Fig. 5(b): the AFS, a plane of rotation lines half way down and the perpendicular arrow.
  - name: fig5b-afs
    camera: {position: [125, -195, 120], look_at: [0, 0, 25], fov: 30 deg}
    extent: {min: [-45, -45, -15], max: [45, 45, 65]}
    show: [mechanism, afs]
panels:
  # Fig. 5: (a) wire 1 pulling, (b) the AFS its pull belongs to.
  - name: fig5-panel
    views: [fig5a-wire1, fig5b-afs]
    captions: [wire 1 pulls with 1 N, the AFS]
