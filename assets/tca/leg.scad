// A trichamber actuator (TCA, Figs. 1 and 8): a cast silicone cylinder with three axial
// chambers, sealed at both ends by end plugs of the same material. Modelled in its leg
// frame as FACT Studio places leg meshes: z along the leg from z = 0 (the ground end), x
// towards chamber 1. Units: mm. FACT Studio stretches the length to each leg it is used on.
//
// Fig. 10's TCAs (Sec. 5.3 and the scene): 0.5298 in across, 4.75 in long, chambers
// 0.125 in across centred 0.13 in from the axis, 4.4 in of their length pressurised.
inch = 25.4;
diameter = 0.5298 * inch;
length = 4.75 * inch;
chamber_diameter = 0.125 * inch;
chamber_offset = 0.13 * inch;
chamber_length = 4.4 * inch;      // the rest of the length is the two end plugs
end_plug = (length - chamber_length) / 2;

$fn = 72;
difference() {
  cylinder(d = diameter, h = length);
  for (k = [0 : 2])
    rotate([0, 0, 120 * k]) translate([chamber_offset, 0, end_plug])
      cylinder(d = chamber_diameter, h = chamber_length, $fn = 32);
}
