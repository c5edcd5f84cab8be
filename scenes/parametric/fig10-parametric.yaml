# yaml-language-server: $schema=../../docs/schema/scene.schema.json
# The three-legged TCA robot of Fig. 10 written once: its radius and leg length as
# parameters, one leg repeated round the z axis by a polar pattern, and the TCA itself (its
# material, section, chambers and mesh) a part included from parts/. `factstudio expand` on
# this file prints the literal scene it stands for; its analysis matches
# scenes/fig10-tca-robot.yaml, whose coordinates were rounded by hand (docs/scene-files.md).
name: Three-legged TCA robot (Fig. 10), parametric
units: {length: in, force: lbf, pressure: psi}
model: large
include: parts/fig10-tca.yaml
parameters:
  R: 1.5574 in                  # the circle the TCAs stand on
  L: 4.75 in                    # a TCA's length
  top: "L + 0.13 in"            # the stage's top surface, 0.13 in above the legs' tops
  d: 0.5298 in                  # a TCA's diameter (solid-cylinder model of Sec. 5.3)
defaults:
  tca: {diameter: d}            # over the part's own defaults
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
  reference_point: [0, 0, top]                # top surface of the stage: origin of X'Y'Z'
  mesh: ../../assets/fig10/stage.glb             # built from its OpenSCAD source beside it (assets/build.sh)
  mesh_units: mm
ground: {mesh: ../../assets/fig10/base.obj, mesh_units: mm}
report:
  axis_plane: y=0                            # Table 2 reports c where the axis crosses y = 0
constraints:
  # Leg 1 on +x, legs 2 and 3 at 120 and 240 deg, named leg1, leg2, leg3.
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
  - name: fig10-robot
    show: [mechanism, constraint_space]
    cutaway: true
