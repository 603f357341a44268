// Fig. 14 of Hall 1999, the falling bottle: an animation in which a bottle tips off a table
// and tumbles to the floor, drawn in pen and ink with white highlight marks. Both Q-maps are
// written inside the bottle's texture, so they are fixed to the bottle (docs/qmap-reference.md
// section 9): the highlight moves over the glass as the bottle turns under the light, but the
// marks that draw it are the bottle's own and do not swim. Two Q-maps in a stack, both with
// five intensity bands:
//  1. shading: black cross-hatching over the lit glass in the two darkest bands, single
//     hatching in the middle one;
//  2. highlights: white slabs in the two brightest bands (I >= 0.6), wider in the brighter.
//
// Render the animation (24 frames; the .ini names the scene relative to the working directory,
// so run it from scenes/, or from anywhere with +IDIR/fig14_falling_bottle.pov):
//   povray-qmap fig14_falling_bottle.ini
// A still (clock 0.35, the bottle in mid-air):
//   povray-qmap +Ifig14_falling_bottle.pov +W480 +H360 +K0.35
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_falling_bottle.pov +Ofig14_falling_bottle.png +W480 +H360 +K0.35
//
// Declare= switches for tests/render/figures_motion_test.cpp:
//   Bottle_Test=1   the highlight Q-map's mask: in black, out white (the light unchanged)
//   Bottle_Test=2   photoreal: both Q-maps pass the light L through, so that I can be read
//   Bottle_Test=3   the bottle's object coordinates as its colour, no Q-maps: r, g, b =
//                   x + 0.5, (y + 0.1) / 2.4, z + 0.5; everything else black
//   Bottle_Follow=1 the camera follows the bottle from closer up (angle 26)
//   Bottle_World=1  changes G: the Q-maps undo the bottle's motion, so that their marks stay
//                   in world space (the coherence test's negative control)
//   Bottle_Tint=0   leaves the shadows' green tinge out (tests/render/figures_test.cpp)
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

#ifndef (Bottle_Test) #declare Bottle_Test = 0; #end
#ifndef (Bottle_Follow) #declare Bottle_Follow = 0; #end
#ifndef (Bottle_World) #declare Bottle_World = 0; #end
#ifndef (Bottle_Tint) #declare Bottle_Tint = 1; #end
#if (Bottle_Test != 0 & Bottle_Test != 1 & Bottle_Test != 2 & Bottle_Test != 3)
   #error concat("fig14_falling_bottle.pov: Bottle_Test is ", str(Bottle_Test, 0, 3), "; allowed: 0, 1, 2, 3\n")
#end

global_settings { assumed_gamma 1.0 }

// The motion: the bottle's centre (0, 1.1, 0 in its own coordinates) leaves the table's edge
// and falls under gravity while the bottle turns over (270 degrees about z, 40 about y), to
// lie on its side on the floor at clock 1.
#declare T = clock;
#declare Centre = <-1.6 + 2.6 * T, 3.3 - 2.85 * T * T, 0>;
#declare Bottle_Motion = transform {
   translate <0, -1.1, 0>
   rotate <0, 40 * T, -270 * T>
   translate Centre
}

#if (Bottle_Follow)
   camera { location Centre + <0, 0.6, -6.5> look_at Centre angle 26
            right x * image_width / image_height }
#else
   camera { location <0.2, 2.4, -9.5> look_at <0.2, 1.6, 0> angle 42
            right x * image_width / image_height }
#end
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 3, -8> color rgb 0.2 shadowless }
background { color #if (Bottle_Test = 0) rgb 1 #else rgb 0 #end }

// ---- the bottle ---------------------------------------------------------------------------
#declare Shading = qmap {
   scale 0.045
   slab_set { normal <1, 1, 0> gap 1 width 0.3 }
   slab_set { normal <1, -1, 0> gap 1 width 0.3 }
   marks { "0111", "0111", "0001", "0000", "0000" }
   #if (Bottle_World) transform { Bottle_Motion inverse } #end
   #if (Bottle_Test = 2)
      in  { operators QM_B_ALONE, QM_A_ALONE }
      out { operators QM_B_ALONE, QM_A_ALONE }
   #else
      in  { color rgb 0 operators QM_A_ALONE, QM_A_ALONE }
      out { operators QM_B_ALONE, QM_A_ALONE }
   #end
}
#declare Highlights = qmap {
   scale 0.07
   slab_set { normal <0, 1, 0.3> gap 1 width 0.2 width_base 0.8 width_bands 5 }
   marks { "00", "00", "00", "01", "01" }
   #if (Bottle_World) transform { Bottle_Motion inverse } #end
   #switch (Bottle_Test)
      #case (1)
         in  { color rgb 0 operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1 operators QM_A_ALONE, QM_A_ALONE }
      #break
      #case (2)
         in  { operators QM_B_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      #break
      #else
         in  { color rgb 1 operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
   #end
}
object { QMap_Obj_Bottle
   #if (Bottle_Test = 3)
      pigment { average pigment_map {
         [1 function { x + 0.5 } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
         [1 function { (y + 0.1) / 2.4 } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
         [1 function { z + 0.5 } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
      } }
      finish { ambient 1 diffuse 0 }
   #else
      pigment { color rgb <0.45, 0.75, 0.55> }
      finish {
         ambient 0.08 diffuse 0.75 specular 0.8 roughness 0.03
         #if (Bottle_Test = 0) lines { profile { width 0.004 } } #end
         qmap { Shading }
         qmap { Highlights }
      }
   #end
   transform { Bottle_Motion }
}

// ---- the table and the floor --------------------------------------------------------------
// Paper-coloured surfaces, hatched only where they are in shadow (the two darkest of five bands),
// and there tinged green: a second Q-map lays translucent green lines across the black ones (A
// over the drawing), so the falling bottle's shadow -- and the table's -- is a tinge that moves
// with the bottle, not a painted patch.
#macro Flat_Or(Figure_Colour)
   #if (Bottle_Test = 3) pigment { color rgb 0 } finish { ambient 1 diffuse 0 }
   #elseif (Bottle_Test = 1) pigment { color rgb 1 } finish { ambient 1 diffuse 0 }
   #else
      pigment { color Figure_Colour }
      finish {
         ambient 0.25 diffuse 0.7
         qmap {
            scale 0.06
            slab_set { normal <1, 0, 1> gap 1 width 0.3 }
            marks { "01", "01", "00", "00", "00" }
            in  { color rgb 0 operators QM_A_ALONE, QM_A_ALONE }
            out { operators QM_B_ALONE, QM_A_ALONE }
         }
         #if (Bottle_Tint & Bottle_Test = 0)
            qmap {                              // the tinge: translucent green across the hatching
               scale 0.05
               slab_set { normal <1, 0, -1> }
               gap 1  width 0.35
               marks { "01", "01", "00", "00", "00" }
               in  { color rgbt <0.1, 0.75, 0.2, 0.6>  operators QM_A_ALONE, QM_A_OVER_B }
               out { operators QM_B_ALONE, QM_B_ALONE }
            }
         #end
      }
   #end
#end
union {
   box { <-4.5, 1.9, -1>, <-1.6, 2.2, 1> }          // the table top; the bottle stood at its edge
   box { <-4.2, 0, -0.8>, <-3.9, 1.9, -0.5> }
   box { <-2.2, 0, -0.8>, <-1.9, 1.9, -0.5> }
   texture { Flat_Or(rgb <0.75, 0.55, 0.35>) }
}
plane { y, 0 texture { Flat_Or(rgb <1, 0.97, 0.9>) } }
plane { z, 4 texture { Flat_Or(rgb <0.95, 0.95, 1>) } }
