// File: tests/render/scenes/pattern.pov
// Description: binary textures from POV-Ray patterns (docs/qmap-reference.md, section 15),
//   for tests/render/pattern_test.cpp.
// Usage (command line):
//   Declare=Variant=0   the tone sphere without a qmap: its pixels are the intensity I
//                       (File_Gamma=1.0)
//   Declare=Variant=1   the tone sphere, the engraving screen (a uniform dither function)
//                       thresholded at 0.9 * 0.75^k over 6 bands, filter off
//   Declare=Variant=2   a square facing the camera lit to one intensity Declare=Level=I
//                       (ambient only), drawn with the stroke texture of
//                       QMap_Tonal_Art_Map; Declare=Filter=0|1
//   Declare=Variant=3   the coherence scene (tests/render/scenes/coherence.pov's Move and
//                       Attach) with the three pattern styles, through squiggle and fracture
//   Declare=Variant=4   the three pattern styles of qmap_styles.inc on three spheres
#version 3.7;
#include "qmap_styles.inc"
global_settings { assumed_gamma 1.0 ambient_light 1 }

#ifndef (Variant) #declare Variant = 1; #end
#ifndef (Level)   #declare Level = 0.5; #end
#ifndef (Filter)  #declare Filter = 0; #end
#ifndef (Move)    #declare Move = 0; #end
#ifndef (Attach)  #declare Attach = 1; #end

#switch (Variant)
#range (0, 1)
  camera { location <0, 0, -4> right x * image_width / image_height look_at 0 angle 40 }
  light_source { <-3, 4, -5> color rgb 1 }
  background { color rgb <0, 1, 0> }
  sphere { 0, 1
    pigment { color rgb 1 }
    finish { ambient 0 diffuse 0.9
      #if (Variant = 1)
        qmap {
          scale 0.04
          pattern { function { QMap_Engraving_Screen(x, y, z) }
                    threshold 0.9 threshold_base 0.75 threshold_bands 6 }
          in { color rgb 0 } out { color rgb 1 }
          filter off
        }
      #end
    }
  }
#break
#case (2)
  camera { orthographic location <0, 0, -5> look_at 0 right x * 2 up y * 2 }
  background { color rgb <0, 1, 0> }
  box { <-1, -1, 0>, <1, 1, 0.1>
    pigment { color rgb 1 }
    finish { ambient Level diffuse 0
      qmap {
        scale 0.8
        pattern { function { QMap_Tone_Ramp(QMap_Strokes_Fn(x, y, z), 0.7, 6) }
                  threshold 0.7 threshold_base 0.7 threshold_bands 6 }
        in { color rgb 0 } out { color rgb 1 }
        filter Filter
      }
    }
  }
#break
#case (3)
  #declare Motion = transform { rotate <25, -40, 10> translate <0.7, -0.4, 1.3> }
  camera { location <0, 0.5, -5> look_at <0, 0, 0> angle 45 #if (Move) transform { Motion } #end }
  light_source { <-4, 6, -5> color rgb 1 #if (Move) transform { Motion } #end }
  background { color rgb <0.2, 0.4, 0.2> }
  #declare Shape = union { sphere { <0, 0, 0>, 1 } torus { 1.4, 0.25 rotate x * 30 } }
  #declare Tex = texture {
    pigment { color rgb 1 }
    finish { ambient 0.05 diffuse 0.9
      qmap {
        rotate <10, 20, 0> scale 0.3
        squiggle { amplitude 0.05 wavelength 0.4 }
        fracture { angle 10 period 2 samples 4 seed 3 }
        pattern { crackle form <1, 0, 0> threshold 0.8 threshold_base 0.8 threshold_bands 4 }
        pattern { function { QMap_Tone_Ramp(QMap_Strokes_Fn(x, y, z), 0.7, 6) } scale 4
                  threshold 0.7 threshold_base 0.7 threshold_bands 6 }
        marks { "0111" }
        in { color rgb 0 } out { color rgb 1 }
        filter off
      }
    }
  }
  #if (Attach)
    object { Shape texture { Tex } #if (Move) transform { Motion } #end }
  #else
    object { Shape #if (Move) transform { Motion } #end texture { Tex } }
  #end
#break
#else
  camera { orthographic location <0, 0, -20> look_at 0 right x * 7.8 up y * 2.6 }
  light_source { <-18, 21, -24> color rgb 0.9 }
  light_source { <24, -6, -18> color rgb 0.2 shadowless }
  background { color rgb 0.8 }
  #declare Pigment = pigment { color rgb <0.95, 0.55, 0.3> }
  sphere { <-2.6, 0, 0>, 1 pigment { Pigment } finish { QMap_F_Line_Engraving } }
  sphere { <0, 0, 0>, 1 pigment { Pigment } finish { QMap_F_Tonal_Art_Map } }
  sphere { <2.6, 0, 0>, 1 pigment { Pigment } finish { QMap_F_Crackle_Stipple } }
#end
