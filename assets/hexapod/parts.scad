// The TCA hexapod (Figs. 2 and 9): a laser-cut acrylic stage and base, and the printed
// clamps that hold each TCA's ends. A 6-6 Stewart layout: base pairs 30 deg apart around
// 0/120/240 deg at radius 2.5 in, stage pairs around 60/180/300 deg at radius 1.6 in, each
// base pair's legs running to the two neighbouring stage pairs; 4.75 in high.
// part = "stage": in the stage frame (origin at the stage's reference point, the legs' top
// ends, z up). part = "base": in the world frame (the legs' feet on z = 0). Units: mm.
part = "stage";
inch = 25.4;
height = 4.75 * inch;
base_radius = 2.5 * inch;
stage_radius = 1.6 * inch;
leg_diameter = 0.5298 * inch;
acrylic = 0.125 * inch;            // 1/8 in sheet
clamp_length = 0.45 * inch;
clamp_wall = 0.09 * inch;

function base_angle(k) = 120 * floor(k / 2) + (k % 2 == 0 ? -15 : 15);
function stage_angle(k) = base_angle(k) + (k % 2 == 0 ? -30 : 30);
function on_circle(r, a, z) = [r * cos(a), r * sin(a), z];
function foot(k) = on_circle(base_radius, base_angle(k), 0);
function head(k) = on_circle(stage_radius, stage_angle(k), height);

// A sleeve round the leg's end at `at`, running `dir` (unit) into the leg.
module clamp(at, dir) {
  axis = cross([0, 0, 1], dir);
  angle = acos(dir[2]);
  translate(at) rotate(a = angle, v = norm(axis) > 1e-9 ? axis : [1, 0, 0])
    difference() {
      cylinder(d = leg_diameter + 2 * clamp_wall, h = clamp_length, $fn = 48);
      translate([0, 0, -1]) cylinder(d = leg_diameter, h = clamp_length + 2, $fn = 48);
    }
}

module hexagon(r, t) { cylinder(r = r, h = t, $fn = 6); }

if (part == "stage") {
  hexagon(stage_radius + 0.55 * inch, acrylic);
  for (k = [0 : 5]) {
    d = foot(k) - head(k);
    clamp(head(k) - [0, 0, height], d / norm(d));
  }
} else {
  translate([0, 0, -acrylic]) hexagon(base_radius + 0.6 * inch, acrylic);
  for (k = [0 : 5]) {
    d = head(k) - foot(k);
    clamp(foot(k), d / norm(d));
  }
}
