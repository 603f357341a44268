// File: tests/render/scenes/tone_sphere.pov
// Description: the tone sphere (tone_test.cpp): a white sphere lit from the upper left, so
//   that I runs from about 0.1 (ambient) to 0.9, on a green background, drawn in one style of
//   qmap_styles.inc; or, with Photo=1, the same finish's lit colour L (the style's Q-maps
//   followed by one that restores L), which the drawing's tone is measured against.
// Usage (command line):
//   Declare=Style=N     the style QMap_Styles[N] of qmap_styles.inc [1: Cross_Hatch]
//   Declare=Photo=0|1   1: the style's finish with its lit colour L restored [0]
//   Declare=Size=R      the sphere's radius, in units (the camera keeps it in frame) [1]
//   Declare=Tone=0|1    0: every Q-map of the style with `tone off` (the paper's Eq. 9) [1]
//   Declare=Tone_Gamma=G  the styles' QMap_Style_Tone_Gamma (their target lum(L)^G) [1]
//   Declare=Screen_Gap=G  the styles' QMap_Style_Screen_Gap (0: marks fixed to the object
//                       alone) [the library's default]
#version 3.7;
#ifndef (Style) #declare Style = 1; #end
#ifndef (Photo) #declare Photo = 0; #end
#ifndef (Size)  #declare Size = 1;  #end
#ifndef (Tone)  #declare Tone = 1;  #end
#if (!Tone) #declare QMap_Style_Tone = off; #end
#ifdef (Screen_Gap) #declare QMap_Style_Screen_Gap = Screen_Gap; #end
#ifdef (Tone_Gamma) #declare QMap_Style_Tone_Gamma = Tone_Gamma; #end
#include "qmap_styles.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4 * Size> look_at 0 angle 35 right x * image_width / image_height }
light_source { <-3, 4, -5> * Size color rgb 1 }
background { color rgb <0, 1, 0> }
sphere { 0, Size
   pigment { color rgb 1 }
   finish {
      QMap_Styles[Style] ambient 0.1 diffuse 0.8 specular 0
      #if (Photo)
         qmap { in  { operators QM_B_ALONE, QM_A_ALONE restore_light on }
                out { operators QM_B_ALONE, QM_A_ALONE restore_light on } }
      #end
   }
}
