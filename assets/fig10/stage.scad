// The stage of the three-legged TCA robot (Fig. 10): a cast plate on the three TCAs with the
// three posts whose tops the FEA tracks (Table 3). Modelled in the stage frame X'Y'Z' as
// FACT Studio places stage meshes: origin at the stage's reference point, the plate's top
// surface, with z up; the TCAs end at its underside. Units: mm.
inch = 25.4;
plate_radius = 2.0 * inch;        // past the TCAs' circle of 1.5574 in
plate_thickness = 0.13 * inch;    // from the TCA ends (4.75 in) to the top surface (4.88 in)
post_circle = 1.25 * inch;        // Table 3's posts: radius 1.25 in...
post_angles = [-22.5, 97.5, 217.5];  // ...at these angles from +x (deg)
post_height = 0.25 * inch;        // their tops at z = 5.13 in, 0.25 in above the top surface
post_diameter = 0.12 * inch;

$fn = 96;
translate([0, 0, -plate_thickness]) cylinder(r = plate_radius, h = plate_thickness);
for (a = post_angles)
  rotate([0, 0, a]) translate([post_circle, 0, -plate_thickness / 2])
    cylinder(d = post_diameter, h = post_height + plate_thickness / 2, $fn = 32);
