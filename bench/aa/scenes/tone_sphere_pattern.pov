// File: bench/aa/scenes/tone_sphere_pattern.pov
// Description: the tone sphere of the anti-aliasing benchmark (tone_sphere.pov) drawn with a
//   binary texture from a pattern (docs/qmap-reference.md, section 15): QMap_Line_Engraving's
//   dither function, lines 0.05 units apart, thresholded by the tone over 8 bands. For
//   bench/aa_pattern.py.
// Usage: povray-qmap +Ibench/aa/scenes/tone_sphere_pattern.pov +Lbench/aa/scenes Declare=QMF=1 +W640 +H480
//   Declare=QMF=0|1   filter off or on (aa_filter.inc) [1]
#version 3.7;
#include "qmap_styles.inc"
#include "aa_filter.inc"
global_settings { assumed_gamma 1.0 }

camera { location <0, 0, -4> right x * image_width / image_height up y look_at <0, 0, 0> angle 40 }
light_source { <-3, 4, -5> color rgb 1 }
background { color rgb <0, 1, 0> }

sphere { <0, 0, 0>, 1
  pigment { color rgb 1 }
  finish {
    ambient 0 diffuse 0.9
    qmap {
      scale 0.05 rotate <0, 0, 18>
      pattern { function { QMap_Tone_Ramp(QMap_Engraving_Screen(x, y, z), 0.75, 8) }
                threshold 0.75 threshold_base 0.75 threshold_bands 8 }
      in  { color rgb 0 }
      out { color rgb 1 }
      AA_Filter()
    }
  }
}
