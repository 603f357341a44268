// Fig. 13 of Hall 1999: "An illustration of the effects of colour composition."
//  * The bottle is drawn with a stack of Q-maps: one for the shading (dark hatching over
//    the lit glass), two "transparent white" Q-maps for the highlights, overlaid, which
//    make the highlight translucent.
//  * Its shadow on the table is tinged green (QMap_Tinted_Shadow): a translucent green
//    laid over the lit colour only in the darkest bands.
//  * The woman in the fur hat (here a head: a white ellipsoid lit by a red and a blue
//    light): the hat's colour comes from a Q-map whose C_out is transparent brown and C_in
//    black, broken up by squiggle and fracture; a second Q-map raises restore_light where
//    in, so small "mirrors" show the reflected light (QMap_Fur).
//
// Render: povray-qmap +Ifig13_colour_composition.pov +W640 +H400
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig13_colour_composition.pov +Ofig13_colour_composition.png +W640 +H400
//
// For the picture test (tests/render/figures_test.cpp), Declare=Fig13_Tint=0 gives the
// table the same finish without the tinting Q-map.
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -7> look_at <0, 1.1, 0> angle 45
         right x * image_width / image_height }
light_source { <-6, 9, -4> color rgb 1 }
light_source { <5, 3, -6> color rgb <0.6, 0.1, 0.1> }      // red
light_source { <-5, 1, -7> color rgb <0.1, 0.15, 0.6> }    // blue
background { color rgb <0.9, 0.88, 0.82> }

// ---- the bottle: shading + two overlaid transparent-white highlight Q-maps -------------
#declare Highlight_Q =
   qmap {
      scale 0.03
      slab_set { normal <1, 1, 0> }
      gap 1  width 0.6
      marks { "00", "00", "00", "00", "01", "11" }
      in  { color rgbt <1, 1, 1, 0.6>  operators QM_A_OVER_B, QM_A_OVER_B }
      out { operators QM_B_ALONE, QM_B_ALONE }
   }
object { QMap_Obj_Bottle translate <-2.2, 0, 0>
   pigment { color rgb <0.2, 0.55, 0.25> }
   finish {
      ambient 0.1 diffuse 0.7 specular 0.9 roughness 0.005
      qmap {                                   // 1. shading: dark hatching over L
         scale 0.035
         gap 1  gap_base 1.6  gap_bands 4  width 0.3
         marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", "00000000" }
         in  { color rgbt <0, 0.05, 0, 0.2>  operators QM_A_OVER_B, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      }
      qmap { Highlight_Q }                     // 2. highlight, one direction
      qmap { Highlight_Q rotate <0, 0, 90> }   // 3. crossing it: the overlap is whiter
   }
}

// ---- the table top, with the green-tinged shadow -----------------------------------
box { <-4, -0.2, -2>, <4, 0, 3>
   pigment { color rgb <0.9, 0.85, 0.75> }
   #ifndef (Fig13_Tint) #declare Fig13_Tint = 1; #end
   #if (Fig13_Tint)
      QMap_Tinted_Shadow(rgb <0.1, 0.8, 0.2>, 0.04)
   #else
      finish { ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02 }  // the macro's, no qmap
   #end
}
plane { z, 3 pigment { color rgb <0.9, 0.88, 0.82> } finish { ambient 0.4 diffuse 0.5 } }

// ---- the head in the fur hat ---------------------------------------------------------
union {
   sphere { 0, 1 scale <0.75, 0.95, 0.8>                       // head (white)
            pigment { color rgb 1 } finish { QMap_F_Photoreal } }
   sphere { 0, 1 scale <0.9, 0.7, 0.95> translate <0, 0.55, 0.05>  // fur hat
            pigment { color rgb 1 } QMap_Fur(rgb <0.45, 0.25, 0.1>, 0.03) }
   cylinder { <0, -1.9, 0>, <0, -0.6, 0>, 0.3                      // neck
              pigment { color rgb 1 } finish { QMap_F_Photoreal } }
   translate <1.4, 1.9, 0.2>
}
