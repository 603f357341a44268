// Seed for fuzz/parser_fuzz.py, written by hand: blended Q-maps (qmap { blend A, B, T }) of
// identifiers, blocks and library styles, and a declared line style used and changed
// (--make-seeds keeps it: it rewrites only seed*.pov)
// expect: ok
#version 3.7;
#include "qmap.inc"
#include "qmap_styles.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -3> look_at 0 angle 40 }
light_source { <4, 6, -5> color rgb 1 }
background { color rgb 0.5 }
#declare Pen = qmap { scale 0.05 gap 1 width 0.3 gap_base 2 gap_bands 3 squiggle { amplitude 0.1 wavelength 1 } }
#declare Ink = qmap { scale 0.08 rotate <0, 0, 45> gap 0.8 width 0.2 in { color rgb <0.2, 0.1, 0> } }
#declare Outline = lines { profile { width 0.005 } inner { angle 40 } boundary off }
#declare Outline2 = Outline
sphere { 0, 1
  pigment { color rgb <0.8, 0.4, 0.2> }
  finish { diffuse 0.8
    qmap { blend Pen, Ink, 0.3 }
    qmap { blend qmap { Pen rotate <0, 0, 90> }, Ink, 0.7 scale 2 }
    lines { Outline2 boundary { width 0.002 } }
  }
}
plane { y, -1 pigment { color rgb 0.9 }
  finish { qmap { blend QMap_F_Cross_Hatch, QMap_F_Pen_And_Ink, 0.5 } lines { Outline } } }
