# yaml-language-server: $schema=../docs/schema/scene.schema.json
# The six-TCA hexapod of Figs. 2 and 9: the Stewart topology of Fig. 7(d) with TCAs for
# wires. Its dimensions are not given in the paper; this scene chooses them: base joints on
# a 2.5 in circle in pairs 30 deg apart around 0, 120, 240 deg, stage joints on a 1.6 in
# circle around 60, 180, 300 deg, 4.75 in above the base. The TCAs are the Fig. 10 robot's
# (0.5298 in, the silicone of Sec. 5.3, chambers 0.13 in off the axis).
name: Six-TCA hexapod (Figs. 2 and 9)
units: {length: in, force: lbf, pressure: psi}
parameters:
  base: 2.5 in                                 # radius of the base joints' circle
  top: 1.6 in                                  # radius of the stage joints' circle
  height: 4.75 in
materials:
  silicone: {E: 316 kPa, G: 117.55 kPa}
calibrations:
  # The TCA calibration that Sec. 6 implies for these actuators: 5 psi ~ 0.00096 lbf and
  # 9.3 psi ~ 0.0118 lbf of axial force with all chambers alike (the linear model's force).
  # blocked_force drives a TCA kept as a rod (--model large): the chamber force with the
  # TCA held at its rest length, which the Fig. 10 scene's large-deflection model matches
  # to the FEA rotations at 5 and 9.3 psi for this same TCA.
  tca:
    points:
      - {pressure: 0 psi, force: 0}
      - {pressure: 5 psi, force: 0.000955 lbf, blocked_force: 0.1508 lbf}
      - {pressure: 9.3 psi, force: 0.0118 lbf, blocked_force: 1.8704 lbf}
# Sec. 6: one air pressure held throughout the robot. Pushing from rest, chambers can only
# add force, and five of the six motions were out of reach; from 7 psi in every chamber
# (about the middle of the calibrated force) each can be let down as well as pumped up,
# and every motion below is reached in both directions, with pressures from 6.3 to 7.6 psi.
operating_point: {pressure: 7 psi}
stage:
  reference_point: [0, 0, height]
  mesh: ../assets/hexapod/stage.glb             # built from its OpenSCAD source beside it (assets/build.sh)
  mesh_units: mm
ground: {mesh: ../assets/hexapod/base.obj, mesh_units: mm}
defaults:
  tca: {diameter: 0.5298, material: silicone, chambers: {offset: 0.13, phase: 0 deg}, calibration: tca, mesh: ../assets/tca/leg.stl, mesh_units: mm}
constraints:
  # legs 1 and 2 15 deg either side of +x at the base and 45 deg at the stage; legs 3-4 and
  # 5-6 the same pair turned by 120 and 240 deg.
  - pattern: {polar: {count: 3, axis: z}}
    entries:
      - {name: "leg{2 * i - 1}", kind: tca, from: ["base * cos(-15 deg)", "base * sin(-15 deg)", 0], to: ["top * cos(-45 deg)", "top * sin(-45 deg)", height]}
      - {name: "leg{2 * i}", kind: tca, from: ["base * cos(15 deg)", "base * sin(15 deg)", 0], to: ["top * cos(45 deg)", "top * sin(45 deg)", height]}
actuation:
  # Fig. 9: three rotations about axes through the stage centre and three translations,
  # each driven by the chamber pressures that Eq. (16) finds, as changes from the
  # operating point within the calibration (0 to 9.3 psi).
  - {name: rotation about x, solve_twist: [0.005, 0, 0, 0, 0.02375, 0]}
  - {name: rotation about y, solve_twist: [0, 0.005, 0, -0.02375, 0, 0]}
  - {name: rotation about z, solve_twist: [0, 0, 0.005, 0, 0, 0]}
  - {name: translation along x, solve_twist: [0, 0, 0, 0.005, 0, 0]}
  - {name: translation along y, solve_twist: [0, 0, 0, 0, 0.005, 0]}
  - {name: translation along z, solve_twist: [0, 0, 0, 0, 0, 0.005]}
views:
  - name: fig9-hexapod
    show: [mechanism, constraint_space]
  - name: fig9a-rotation-about-x
    show: [mechanism]
    motions: [rotation about x]
    exaggeration: 8
  - name: fig9b-rotation-about-y
    show: [mechanism]
    motions: [rotation about y]
    exaggeration: 8
  - name: fig9c-rotation-about-z
    show: [mechanism]
    motions: [rotation about z]
    exaggeration: 8
  - name: fig9d-translation-along-x
    show: [mechanism]
    motions: [translation along x]
    exaggeration: 8
  - name: fig9e-translation-along-y
    show: [mechanism]
    motions: [translation along y]
    exaggeration: 8
  - name: fig9f-translation-along-z
    show: [mechanism]
    motions: [translation along z]
    exaggeration: 8
panels:
  # Fig. 9 as the paper sets it: the six motions in two rows of three, drawn with one camera.
  - name: fig9-panel
    views: [fig9a-rotation-about-x, fig9b-rotation-about-y, fig9c-rotation-about-z, fig9d-translation-along-x, fig9e-translation-along-y,
            fig9f-translation-along-z]
    columns: 3
    captions: [rotation about x, rotation about y, rotation about z, translation along x, translation along y, translation along z]
