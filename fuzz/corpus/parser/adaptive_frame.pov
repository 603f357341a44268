// Seed for fuzz/parser_fuzz.py (hand-written): M and the fracture angle adapting to I
// (docs/qmap-reference.md section 5.1.1), on a copy as well.
#version 3.7;
#include "qmap.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at 0 angle 40 }
light_source { <4, 6, -5> color rgb 1 }
background { color rgb 0.5 }
#declare Pen = qmap {
  scale 0.05 rotate_base <0, 10, 30> rotate_bands 3 scale_base <1.5, 1.2, 1> scale_bands 2
  fracture { angle 5 angle_base 2 angle_bands 3 period 2 samples 4 seed 1 }
  gap 1 gap_bands 2 gap_base 2 width 0.25
}
sphere { 0, 1
  pigment { color rgb <0.8, 0.4, 0.2> }
  finish { diffuse 0.8 qmap { Pen translate x } }
}
plane { y, -1 pigment { color rgb 0.9 } finish { qmap { scale 0.1 rotate_base y*45 rotate_bands 2 marks { "00000001" } } } }
