// Seed for fuzz/parser_fuzz.py, written by hand: a lines block beside the qmap features
// (--make-seeds keeps it: it rewrites only seed*.pov)
// expect: ok
#version 3.7;
#include "qmap.inc"
#include "qmap_styles.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at 0 angle 40 }
light_source { <4, 6, -5> color rgb 1 }
background { color rgb 0.5 }
sphere { 0, 1
  pigment { color rgb <0.8, 0.4, 0.2> }
  finish { diffuse 0.8 specular 0.2
    qmap { scale 0.1 marks { "00000011" } }
    lines { profile { width 0.006 width_base 2 width_bands 3 color rgb <0.1, 0, 0> }
            inner { width 0.003 angle 40 } boundary off samples 12 }
  }
}
plane { y, -1 pigment { color rgb 0.9 } finish { qmap { scale 0.1 marks { "00000001" } } } }
