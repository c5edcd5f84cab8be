# yaml-language-server: $schema=../docs/schema/scene.schema.json
# The paper's three-legged soft robot (Fig. 10), analysed as in Sec. 6 and Table 2.
# Geometry from the figure as worked out in the reference notes: three vertical TCAs of
# length L = 4.75 in on a circle of radius R = 1.5574 in (leg 1 on +x, legs 2 and 3 at 120
# and 240 deg), each modelled as a solid cylinder of diameter 0.5298 in (Sec. 5.3). One leg
# is written and repeated round z (docs/scene-files.md, Patterns); `factstudio expand`
# prints the three.
name: Three-legged TCA robot (Fig. 10)
description: >
  Three trichamber actuators in parallel between a fixed base and a rigid stage. With all
  three chambers of a TCA pressurised alike, each TCA imparts a pure axial force.
units: {length: in, force: lbf, pressure: psi}
parameters:
  R: 1.5574 in                               # the circle the TCAs stand on
  L: 4.75 in                                 # a TCA's length
# Motions by both models side by side: the linear FACT model of the paper, and beside it the
# large-deflection model (every leg a rod; the TCAs driven from inside by their chambers).
model: large
materials:
  silicone: {E: 316 kPa, G: 117.55 kPa}      # Mold Star 16 FAST, measured in Sec. 5.3
calibrations:
  # The paper's FEA pairing (Sec. 6): at 5 and 9.3 psi in all chambers, the force whose
  # rotation matches the FEA's (0.0299 and 0.3693 rad; the linear model prints these as
  # 0.0010 and 0.0118 lbf). Each model matches with its own prediction, so with
  # --model large the TCAs, kept as rods, get the blocked chamber forces that match.
  fea:
    points:
      - {pressure: 0 psi, force: 0}
      - {pressure: 5 psi, match_rotation: 0.0299}
      - {pressure: 9.3 psi, match_rotation: 0.3693}
stage:
  reference_point: [0, 0, 4.88]              # top surface of the stage: origin of X'Y'Z'
  mesh: ../assets/fig10/stage.glb             # built from its OpenSCAD source beside it (assets/build.sh)
  mesh_units: mm
ground: {mesh: ../assets/fig10/base.obj, mesh_units: mm}
report:
  axis_plane: y=0                            # Table 2 reports c where the axis crosses y = 0
defaults:
  # Every TCA: a solid cylinder of silicone (Sec. 5.3) with three chambers, driven through
  # the FEA calibration.
  tca: {diameter: 0.5298, material: silicone, chambers: {offset: 0.13, phase: 0 deg, diameter: 0.125, length: 4.4},
        calibration: fea, mesh: ../assets/tca/leg.stl, mesh_units: mm}
constraints:
  # Leg 1 on +x, legs 2 and 3 turned by 120 and 240 deg about z: leg1, leg2, leg3.
  - {name: "leg{i}", kind: tca, from: [R, 0, 0], to: [R, 0, L], pattern: {polar: {count: 3, axis: z}}}
measured_motions:
  # Table 3: FEA positions of the tops of posts 1-3 for pressures in all chambers of leg 1.
  - name: FEA 5 psi (Table 3)
    pressure: 5 psi
    before: [[1.1549, -0.4784, 5.1300], [-0.9917, -0.7610, 5.1300], [-0.1632, 1.2393, 5.1300]]
    after:  [[1.0719, -0.4784, 5.1873], [-1.0736, -0.7610, 5.1231], [-0.2455, 1.2393, 5.1479]]
  - name: FEA 9.3 psi (Table 3)
    pressure: 9.3 psi
    before: [[1.1549, -0.4784, 5.1300], [-0.9917, -0.7610, 5.1300], [-0.1632, 1.2393, 5.1300]]
    after:  [[0.0809, -0.4736, 5.7101], [-1.9209, -0.7566, 4.9356], [-1.1478, 1.2438, 5.2322]]
actuation:
  # The paper chose each force so that the predicted rotation matches the FEA's, then
  # printed it rounded to 0.0001 lbf (0.0010 and 0.0118 lbf).
  - {name: leg1 axial force matching FEA 5 psi, constraint: leg1, match_motion: FEA 5 psi (Table 3)}
  - {name: leg1 axial force matching FEA 9.3 psi, constraint: leg1, match_motion: FEA 9.3 psi (Table 3)}
  - {name: leg1 0.0118 lbf as printed, constraint: leg1, force: 0.0118 lbf}
  # Chamber pressures through the calibration (chamber offset 0.13 in, chosen here: the
  # paper gives the chamber layout only in Fig. 8).
  - {name: leg1 at 5 psi, constraint: leg1, pressures: [5 psi, 5 psi, 5 psi]}
  - {name: leg1 at 9.3 psi, constraint: leg1, pressures: [9.3 psi, 9.3 psi, 9.3 psi]}
  - {name: leg1 chamber 1 at 5 psi, constraint: leg1, pressures: [5 psi, 0 psi, 0 psi]}
views:
  # Fig. 10: the robot, its three TCAs and their constraint lines.
  - name: fig10-robot
    show: [mechanism, constraint_space]
    cutaway: true
  # Fig. 11(a): the analytical twist axis of TCA (1) and the FEA twist axes (greens).
  - name: fig11a-twists
    model: linear                    # the paper's figure: its analytical (small-motion) axis
    show: [mechanism]
    motions: [leg1 axial force matching FEA 5 psi, FEA 5 psi (Table 3), FEA 9.3 psi (Table 3)]
    markers: [[1.1549, -0.4784, 5.1300], [-0.9917, -0.7610, 5.1300], [-0.1632, 1.2393, 5.1300]]   # the posts at rest
    labels: [{text: "(1)", at: [R, 0, 2.0]}, {text: "X'Y'Z'", at: [0, 0, 4.88]}]
  # The 9.3 psi case solved at large deflection: stage and legs at the solved pose and
  # shapes, and the solved motion's finite-screw axis beside the FEA motion's.
  - name: fig10-large-9.3psi
    show: [mechanism]
    motions: [leg1 at 9.3 psi, "FEA 9.3 psi (Table 3) [exact finite screw]"]
    markers: [[1.1549, -0.4784, 5.1300], [-0.9917, -0.7610, 5.1300], [-0.1632, 1.2393, 5.1300]]
  # The stage's reach over every chamber's calibrated range at large deflection (as
  # `factstudio workspace` samples it; docs/workspace.md): the reached positions' hull, the
  # samples shaded by how evenly the chambers steer the stage there, the extreme poses.
  - name: fig10-workspace
    show: [mechanism]
    workspace: {samples: 1000}
animations:
  # Sec. 6: pressurising all chambers of TCA (1) from 0 to 9.3 psi, the FEA's range, solved
  # at large deflection (the plot shows both models' curves and the FEA points).
  - {name: leg1-pressure-sweep, actuation: leg1, sweep: "0:9.3psi", frames: 24, view: fig11a-twists, exaggeration: 1}
turntables:
  # The robot seen from every side, chambers cut open towards the camera as it turns.
  - {name: robot-turntable, view: fig10-robot, frames: 36}
