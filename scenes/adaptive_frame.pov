// M and the fracture adapting to the light (docs/qmap-reference.md section 5.1.1):
// one hatch, three ways. Left: rotate_base turns the lines by 30 degrees per band,
// from the dark side to the light. Middle: scale_base spaces them 1.8 times wider per
// band. Right: the fracture's angle grows from 3 to 48 degrees per band (angle_base 4).
//   povray-qmap +Iscenes/adaptive_frame.pov +W480 +H180
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/adaptive_frame.pov +Oadaptive_frame.png +W480 +H180
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -10> look_at 0 angle 48 right x*image_width/image_height }
light_source { <-20, 6, -10> rgb 1 }
background { rgb 1 }
#declare Hatch = qmap {
  scale 0.07
  slab_set { normal x } marks { "01" }
  gap 1 width 0.35
}
#declare Paper = finish { ambient 0.04 diffuse 1 }
sphere { <-2.6, 0, 0>, 1.15 pigment { rgb 1 }
  finish { Paper qmap { Hatch rotate_base <0, 0, 30> rotate_bands 3 } } }
sphere { <0, 0, 0>, 1.15 pigment { rgb 1 }
  finish { Paper qmap { Hatch scale_base 1.8 scale_bands 3 } } }
sphere { <2.6, 0, 0>, 1.15 pigment { rgb 1 }
  finish { Paper qmap { Hatch fracture { angle 3 angle_base 4 angle_bands 3 samples 8 period 0.6 seed 2 } } } }
