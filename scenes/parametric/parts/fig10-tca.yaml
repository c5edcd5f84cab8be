# The trichamber actuator of Fig. 10 (Sec. 5.3) as a part: its silicone, and the section,
# chambers, calibration and mesh every TCA of a scene that includes this file takes unless it
# says otherwise. Paths here are relative to this file; quantities carry their units, since
# the including scene chooses its own.
materials:
  silicone: {E: 316 kPa, G: 117.55 kPa}      # Mold Star 16 FAST, measured in Sec. 5.3
defaults:
  tca:
    diameter: 0.5298 in                      # solid-cylinder model of Sec. 5.3
    material: silicone
    calibration: fea
    chambers: {offset: 0.13 in, phase: 0 deg, diameter: 0.125 in, length: 4.4 in}
    mesh: ../../../assets/tca/leg.stl
    mesh_units: mm
