// The base of the three-legged TCA robot (Fig. 10): a plate under the three TCAs, with a
// socket round each TCA's foot and a port for its three chambers' tubes. In the world
// frame (ground meshes are): the TCAs stand on its top surface, z = 0. Units: mm.
inch = 25.4;
leg_circle = 1.5574 * inch;
leg_diameter = 0.5298 * inch;
plate_radius = 2.3 * inch;
plate_thickness = 0.25 * inch;
socket_height = 0.2 * inch;
socket_wall = 0.08 * inch;

$fn = 96;
difference() {
  union() {
    translate([0, 0, -plate_thickness]) cylinder(r = plate_radius, h = plate_thickness);
    for (k = [0 : 2]) rotate([0, 0, 120 * k]) translate([leg_circle, 0, -0.01])
      difference() {
        cylinder(d = leg_diameter + 2 * socket_wall, h = socket_height + 0.01, $fn = 64);
        translate([0, 0, 0.01]) cylinder(d = leg_diameter, h = socket_height + 0.01, $fn = 64);
      }
  }
  // The tube ports: one radial bore into each socket, from the plate's rim.
  for (k = [0 : 2]) rotate([0, 0, 120 * k + 60]) translate([0, 0, -plate_thickness / 2])
    rotate([0, 90, 0]) cylinder(d = 0.12 * inch, h = plate_radius + 1, $fn = 24);
}
