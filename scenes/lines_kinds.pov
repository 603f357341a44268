// Feature lines (docs/qmap-reference.md section 14): the three kinds on a box,
// a cylinder, a sphere and the floor they stand on. Profile lines black and
// heavier, inner lines (creases) black, boundary lines red.
//   povray-qmap +Iscenes/lines_kinds.pov +W400 +H300
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/lines_kinds.pov +Olines_kinds.png +W400 +H300
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <3, 4, -5> look_at <0, 0.5, 0> angle 50 right x*image_width/image_height }
light_source { <5, 10, -8> rgb 1 }
background { rgb 1 }
#declare Ink = finish {
  diffuse 0.8 ambient 0.2
  lines {
    profile  { width 0.006 }
    inner    { width 0.004 angle 45 }
    boundary { width 0.004 color rgb <0.8, 0, 0> }
  }
}
box { -1, 1 translate <-1, 1, 0.5> pigment { rgb <0.9, 0.9, 0.6> } finish { Ink } }
cylinder { <1.2, 0, -0.5>, <1.2, 1.5, -0.5>, 0.6 pigment { rgb <0.6, 0.8, 0.9> } finish { Ink } }
sphere { <0.3, 0.6, -2>, 0.6 pigment { rgb <0.9, 0.6, 0.6> } finish { Ink } }
plane { y, 0 pigment { rgb 0.8 } finish { Ink } }
