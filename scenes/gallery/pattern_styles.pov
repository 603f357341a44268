// The binary textures from patterns of qmap_styles.inc (docs/qmap-reference.md, section 15).
// Top: QMap_F_Line_Engraving, QMap_F_Tonal_Art_Map and QMap_F_Crackle_Stipple on the
// reference sphere. Bottom: the stroke texture of QMap_Tonal_Art_Map on six tiles lit to the
// centres of its six tone bands, lightest on the left: each darker tone keeps the strokes of
// the lighter ones and adds its own (hatching, then cross-hatching, then a third direction).
// Produces docs/images/pattern_styles.png:
//   cd scenes/gallery && povray-qmap +Ipattern_styles.pov +O../../docs/images/pattern_styles.png \
//       +W900 +H470 -A
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/gallery/pattern_styles.pov +Opattern_styles.png +W900 +H470 -A
#version 3.7;
#include "qmap_styles.inc"
global_settings { assumed_gamma 1.0 ambient_light 1 }

camera { orthographic location <0, 0, -20> look_at <0, -0.85, 0> right x * 7.8 up y * 4.07 }
light_source { <-18, 21, -24> color rgb 0.9 }
light_source { <24, -6, -18> color rgb 0.2 shadowless }
background { color rgb 1 }

#declare Pigment = pigment { color rgb <0.95, 0.55, 0.3> }
sphere { <-2.6, 0, 0>, 1 pigment { Pigment } finish { QMap_F_Line_Engraving } }
sphere { <0, 0, 0>, 1 pigment { Pigment } finish { QMap_F_Tonal_Art_Map } }
sphere { <2.6, 0, 0>, 1 pigment { Pigment } finish { QMap_F_Crackle_Stipple } }

#declare K = 0;
#while (K < 6)
   box { <-0.55, -0.55, 0>, <0.55, 0.55, 0.1>
      pigment { color rgb 1 }
      finish { ambient (5.5 - K) / 6 diffuse 0
         qmap {
            scale 2.5
            pattern { function { QMap_Tone_Ramp(QMap_Strokes_Fn(x, y, z), 0.7, 6) }
                      threshold 0.7 threshold_base 0.7 threshold_bands 6 }
            in { color rgb <0.1, 0.08, 0.06> } out { color rgb 1 }
         }
      }
      no_shadow
      translate <(K - 2.5) * 1.25, -2.0, 0>
   }
   #declare K = K + 1;
#end
