// Seed for fuzz/parser_fuzz.py: binary textures from patterns (docs/qmap-reference.md,
// section 15), a slab set and two patterns, one a function of an image pattern.
#version 3.7;
#include "qmap_styles.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at 0 angle 40 }
light_source { <4, 6, -5> color rgb 1 }
background { color rgb 0.5 }
#declare Pen = qmap { pattern { granite scale 2 turbulence 0.2 threshold 0.6 } }
sphere { 0, 1
  pigment { color rgb <0.8, 0.4, 0.2> }
  finish { diffuse 0.8
    qmap {
      scale 0.06
      slab_set { normal y gap 1 width 0.2 }
      pattern { crackle form <1, 0, 0> metric 2 threshold 0.5 threshold_base 0.8 threshold_bands 4 }
      pattern { function { QMap_Tone_Ramp(QMap_Strokes_Fn(x, y, z), 0.7, 6) } rotate z * 30
                threshold 0.7 threshold_base 0.7 threshold_bands 6 }
      marks { "01101001", "00010111" }
      in  { color rgb 0 } out { color rgb 1 }
    }
    qmap { Pen scale 0.5 in { color rgb <0, 0, 0.5> operators 1, 0 } }
  }
}
