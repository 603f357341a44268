// Seed for fuzz/parser_fuzz.py (hand-written): identifiers, copies, stacks, every stage.
#version 3.7;
#include "qmap.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at 0 angle 40 }
light_source { <4, 6, -5> color rgb 1 }
background { color rgb 0.5 }
#declare Pen = qmap {
  scale 0.05 rotate <0, 30, 0>
  squiggle { amplitude 0.2 wavelength 1 amplitude_base 2 amplitude_bands 2
    amplitude_noise { range <0.5, 1.5> samples 8 period 4 seed 1 }
    wavelength_noise { range <0.8, 1.2> samples 8 period 4 seed 2 } }
  fracture { angle 15 period 4 samples 4 seed 3 }
  gap 1 gap_base 2 gap_bands 3 width 0.2 width_base 2 width_bands 3
  slab_set { normal z origin <0, 0, 0> gap 0.8 }
  slab_set { normal <1, 1, 0> origin <0.1, 0, 0> width 0.3 width_bands 2 }
  marks { "0111", "0001" }
  in  { color rgb 0 operators QM_A_OVER_B, QM_A_ALONE restore_light off }
  out { color_map { [0 rgb 1] [1 rgbt <1, 1, 1, 0.5>] } operators QM_A_ALONE, QM_A_ATOP_B restore_diffuse on }
  light_opacity 1 diffuse_opacity 0.9 width_adjust on
}
#declare Wash = finish { diffuse 0.8 qmap { Pen scale 2 } }
sphere { 0, 1
  pigment { color rgb <0.8, 0.4, 0.2> }
  finish { Wash qmap { Pen marks { "01", "11" } slab_set { normal x } } qmap { qmap { Pen } translate 1 } }
  scale <1, 1.2, 1>
}
plane { y, -1 pigment { color rgb 0.9 } finish { qmap { matrix <1,0,0, 0,1,0, 0,0.5,1, 0,0,0> marks { "00000001" } } } }
