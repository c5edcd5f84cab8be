// A wire flexure (Figs. 3-7): a straight round wire in its leg frame, z from 0 (the ground
// end) to its length; FACT Studio stretches it to each leg. Units: mm.
diameter = 1;
length = 50;
cylinder(d = diameter, h = length, $fn = 24);
