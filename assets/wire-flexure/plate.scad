// The stage, or the base, of a wire-flexure robot (Figs. 3-7): an aluminium plate with a
// clamping boss at each wire's end. `points` are the wire ends in the part's frame (stage:
// origin at the stage's reference point; base: the world), `side` is +1 where the plate
// sits above the wire ends (a stage) and -1 below them (a base). Units: mm.
// assets/build.sh builds it for each figure with openscad -D.
points = [[25, 0, 0], [-12.5, 21.650635, 0], [-12.5, -21.650635, 0]];
side = 1;
thickness = 3;
margin = 8;
boss_diameter = 5;
boss_height = 2.5;

radius = max([for (p = points) norm([p[0], p[1]])]) + margin;
$fn = 96;
translate([0, 0, side > 0 ? 0 : -thickness]) cylinder(r = radius, h = thickness);
for (p = points)
  translate([p[0], p[1], side > 0 ? -boss_height : 0]) cylinder(d = boss_diameter, h = boss_height + 0.01, $fn = 32);
