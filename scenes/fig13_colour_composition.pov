// Fig. 13 of Hall 1999: "An illustration of the effects of colour composition."
//  * The bottle is drawn with a stack of Q-maps: one for the shading (dark hatching over
//    the lit glass), two "transparent white" Q-maps for the highlights, crossed and
//    overlaid, which make the highlight translucent: their lines are drawn where the glass
//    is lit (I >= 0.4, the upper three of five bands), and where both cross it is whiter.
//  * Its shadow on the table is tinged green: a translucent green hatching (opacity 0.55)
//    laid over the lit colour only in the bands with I < 0.6, so the table shows between
//    the green lines (the paper's "subtle effect": a tinge, not a painted shadow).
//  * The woman in the fur hat (here a head with a face: a white model lit by a red and a
//    blue light, which show on the face): the hat's colour comes from a Q-map whose C_out
//    is transparent brown and C_in black, broken up by squiggle and fracture into strokes
//    of fur shadow; a second Q-map raises restore_light where in, so small "mirrors" show
//    the reflected light.
//
// Render: povray-qmap +Ifig13_colour_composition.pov +W640 +H400
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig13_colour_composition.pov +Ofig13_colour_composition.png +W640 +H400
//
// For the picture tests (tests/render/figures_test.cpp): Declare=Fig13_Tint=0 gives the
// table the same finish without the tinting Q-map; Declare=Fig13_Highlight_Test=1 draws the
// first highlight Q-map's in-colour opaque red and lets the second pass its input (B_ALONE,
// A_ALONE), =2 the second's opaque blue with the first passing, =3 lets all three of the bottle's
// Q-maps pass (the bottle's lit colour L, whose max is I). Declare=Fig13_Fur_Test=1 draws the
// fur's marks opaque black on white (its mirrors passing), =2 the hat flat red (a mask).
// Only colours change, never G.
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 }

camera { location <0, 2.5, -8.5> look_at <0, 1.45, 0> angle 45
         right x * image_width / image_height }
light_source { <-6, 9, -4> color rgb 0.85 }
light_source { <6, 3, -5> color rgb <0.75, 0.12, 0.1> }     // red, from the right
light_source { <-4, 1.5, -7> color rgb <0.12, 0.18, 0.75> } // blue, from the left
background { color rgb <0.9, 0.88, 0.82> }

// ---- the bottle: shading + two crossed transparent-white highlight Q-maps ------------
#ifndef (Fig13_Highlight_Test) #declare Fig13_Highlight_Test = 0; #end
#macro Highlight_Q(Which)
   qmap {
      scale 0.06
      slab_set { normal <1, 1, 0> }
      gap 1  width 0.45
      marks { "00", "00", "01", "01", "01" }   // lines where I >= 0.4
      #if (Fig13_Highlight_Test = 0)
         in  { color rgbt <1, 1, 1, 0.45>  operators QM_A_OVER_B, QM_A_OVER_B }
      #elseif (Fig13_Highlight_Test = Which)
         in  { color rgb (Which = 1 ? <1, 0, 0> : <0, 0, 1>)  operators QM_A_ALONE, QM_A_ALONE }
      #else
         in  { operators QM_B_ALONE, QM_A_ALONE }
      #end
      out { operators QM_B_ALONE, QM_B_ALONE }
   }
#end
object { QMap_Obj_Bottle translate <-2.0, 0, -0.3>
   pigment { color rgb <0.25, 0.68, 0.3> }
   finish {
      ambient 0.1 diffuse 0.8 specular 0.9 roughness 0.005
      qmap {                                   // 1. shading: dark hatching over L
         scale 0.05
         gap 1  gap_base 1.6  gap_bands 4  width 0.3
         marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", "00000000" }
         #if (Fig13_Highlight_Test = 3)
            in  { operators QM_B_ALONE, QM_A_ALONE }
            out { operators QM_B_ALONE, QM_A_ALONE }
         #else
            in  { color rgbt <0, 0.05, 0, 0.2>  operators QM_A_OVER_B, QM_A_ALONE }
            out { operators QM_B_ALONE, QM_A_ALONE }
         #end
      }
      qmap { Highlight_Q(1) }                            // 2. highlight, one direction
      qmap { Highlight_Q(2) rotate <0, 0, 90> }          // 3. crossing it: the overlap is whiter
   }
}

// ---- the table top, with the green-tinged shadow -----------------------------------
#declare Table_Finish = finish { ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02 }
box { <-5, -0.2, -5>, <5, 0, 3>
   pigment { color rgb <0.9, 0.85, 0.75> }
   #ifndef (Fig13_Tint) #declare Fig13_Tint = 1; #end
   finish { Table_Finish
      #if (Fig13_Tint)
         qmap {                                 // green hatching in the shadow bands only
            scale 0.07
            slab_set { normal <1, 0, 1> }
            gap 1  width 0.4
            marks { "01", "01", "01", "00", "00" }   // five bands: I < 0.6
            in  { color rgbt <0.1, 0.8, 0.2, 0.45>  operators QM_A_OVER_B, QM_A_ALONE }
            out { operators QM_B_ALONE, QM_A_ALONE }
         }
      #end
   }
}
plane { z, 3 pigment { color rgb <0.9, 0.88, 0.82> } finish { ambient 0.4 diffuse 0.5 } }

// ---- the head in the fur hat ---------------------------------------------------------
// The fur: C_out transparent brown over the lit white, C_in black broken by squiggle and
// fracture (slabs 0.075 to 0.1 units wide, 7 to 9 pixels at 640x400, broken by a gentle
// squiggle into strokes of median thickness 5 pixels: figures.Fig13FurMarksAreStrokes); the
// mirrors (0.04 units, 3 to 4 pixels) restore L.
#ifndef (Fig13_Fur_Test) #declare Fig13_Fur_Test = 0; #end
#declare Fur_Finish = finish {
   ambient 0.15 diffuse 0.75 specular 0.6 roughness 0.01
   qmap {
      scale 0.2
      squiggle { amplitude 0.6 wavelength 1.8
                 amplitude_noise  { range <0.6, 1.4> samples 4 period 16 seed 41 }   // slow noise: finer
                 wavelength_noise { range <0.6, 1.4> samples 4 period 16 seed 42 } } // breaks to specks
      fracture { angle 35 period 3 samples 3 seed 43 }
      slab_set { normal <1, 0.2, 0> }
      slab_set { normal <0, 1, 0.3> }
      gap 1
      width 0.5  width_base 1.15  width_bands 3
      width_adjust off                       // keep the strokes wide where the slabs graze
      marks { "0111", "0111", "0011", "0000" }   // cross strokes, then one set's, then none
      in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
      out { color rgbt <0.45, 0.25, 0.1, 0.15>  operators QM_A_OVER_B, QM_A_ALONE }
      #if (Fig13_Fur_Test = 1) out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE } #end
   }
   qmap {
      scale 0.16
      squiggle { amplitude 0.5 wavelength 1.3 }
      fracture { angle 30 period 4 samples 4 seed 44 }
      slab_set { normal <0.3, 1, 0> }
      gap 1  width 0.25
      marks { "00", "00", "01", "01" }
      in  { restore_light on  operators QM_B_ALONE, QM_A_ALONE }
      out { operators QM_B_ALONE, QM_B_ALONE }
      #if (Fig13_Fur_Test = 1) in { restore_light off  operators QM_B_ALONE, QM_B_ALONE } #end
   }
}
#declare Skin = texture { pigment { color rgb 1 } finish { QMap_F_Photoreal } }
#declare Dark = texture { pigment { color rgb 0.05 } finish { ambient 0.1 diffuse 0.5 specular 0.4 } }
union {
   sphere { 0, 1 scale <0.75, 0.95, 0.8> texture { Skin } }          // head (white)
   sphere { <-0.26, 0.12, -0.66>, 0.085 texture { Dark } }           // eyes
   sphere { < 0.26, 0.12, -0.66>, 0.085 texture { Dark } }
   sphere { <0, -0.1, -0.8>, 0.11 scale <1, 1.3, 1> texture { Skin } }  // nose
   torus { 0.18, 0.03 rotate 90 * x scale <1, 0.45, 1> translate <0, -0.42, -0.7>
           clipped_by { plane { y, -0.42 } }
           pigment { color rgb <0.5, 0.08, 0.08> } finish { ambient 0.1 diffuse 0.6 } }  // mouth
   sphere { 0, 1 scale <0.92, 0.7, 0.97> translate <0, 0.78, 0.1>    // fur hat
            #if (Fig13_Fur_Test = 2) pigment { color rgb <1, 0, 0> } finish { ambient 1 diffuse 0 }
            #else pigment { color rgb 1 } finish { Fur_Finish } #end }
   cylinder { <0, -1.9, 0>, <0, -0.6, 0>, 0.3 texture { Skin } }     // neck
   translate <1.5, 1.9, 0.2>
}
