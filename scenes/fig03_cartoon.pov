// Fig. 3 of Hall 1999: "A 3D image rendered in a style reminiscent of childhood cartoons."
// A boat on a sea whose waves are drawn by a time-dependent squiggle (the sea moves:
// the squiggle's wavelength and the Q-map's translation depend on clock), a snowman on an
// island, flat toon bands (QMap_Toon's colour map: shadow, flat, highlight) with black ink
// lines in the shadow band (I < 0.5: here the snowman's shaded side, his hat and the
// island's far end; the boat faces the light). QMap_Toon's own lines lie in I < 1/8, which
// this scene's ambient light never reaches, and are 0.009 units wide (under a pixel here),
// so the scene writes the toon out with wider lines (0.03 units, spacing 0.12) in four
// bands of 8. Declare=Fig03_Lines=0 (for the picture test) leaves the lines out.
//
// Render a still:     povray-qmap +Ifig03_cartoon.pov +W640 +H400
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig03_cartoon.pov +Ofig03_cartoon.png +W640 +H400
// Render the moving sea (24 frames):
//   povray-qmap +Ifig03_cartoon.pov +W320 +H200 +KFI1 +KFF24 +KI0 +KF1
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 }

#declare T = clock;

camera { location <0, 2.2, -9> look_at <0, 0.9, 0> angle 45
         right x * image_width / image_height }
light_source { <-8, 12, -10> color rgb 1 }
light_source { <6, 4, -8> color rgb 0.25 shadowless }

#declare Cartoon_Map =                       // QMap_Toon(0.5, 0.9, ..)'s bands
   color_map {
      [0    color rgbt <0, 0, 0, 0.45>]
      [0.5  color rgbt <0, 0, 0, 0.45>]
      [0.5  color rgbt <0, 0, 0, 1>]
      [0.9  color rgbt <0, 0, 0, 1>]
      [0.9  color rgbt <1, 1, 1, 0.35>]
      [1    color rgbt <1, 1, 1, 0.35>]
   }
#ifndef (Fig03_Lines) #declare Fig03_Lines = 1; #end   // 0: the toon bands without the lines
#declare Cartoon = finish {
   ambient 0.15 diffuse 0.75 specular 0.5 roughness 0.01
   qmap {
      scale 0.12
      slab_set { normal <1, 1, 0> }
      width 0.25
      #if (Fig03_Lines)
         marks { "01", "01", "01", "01", "00", "00", "00", "00" }   // lines where I < 0.5
      #else
         marks { "00" }
      #end
      in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
      out { color_map { Cartoon_Map }  operators QM_A_ALONE, QM_A_OVER_B }
   }
}

// the sea: flat toon blue, with white wave crests and dark troughs made by a squiggle
// that moves with the clock (translate) and breathes (wavelength)
plane { y, 0
   pigment { color rgb <0.1, 0.45, 0.85> }
   finish {
      ambient 0.2 diffuse 0.7
      qmap {
         scale <0.7, 1, 0.3>
         translate <T * 2.8, 0, -T * 1.4>
         squiggle { amplitude 0.6 wavelength 3 + 0.8 * sin(2 * pi * T)
                    amplitude_noise  { range <0.6, 1.4> samples 4 period 12 seed 1 } }
         slab_set { normal z  gap 1 width 0.14 }
         slab_set { normal <1, 0, 0.4>  origin <0, 0, 0.5> gap 2.3 width 0.35 }
         width_adjust off
         marks { "0001", "0101", "0100", "0100" }
         in  { color rgb <0.92, 0.97, 1>  operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_A_ALONE, QM_B_ALONE }
      }
   }
}

// the sky: a plain gradient (sky_sphere is not Q-mapped: it has no finish)
sky_sphere { pigment { gradient y color_map { [0 color rgb <0.75, 0.88, 1>] [1 color rgb <0.35, 0.6, 1>] } } }

// the sun, flat
disc { <4.5, 5.2, 12>, <0, 0, -1>, 1.2
   pigment { color rgb <1, 0.85, 0.1> } finish { ambient 1 diffuse 0 } }

// the boat
union {
   object { QMap_Obj_Boat pigment { color rgb <0.85, 0.2, 0.1> } }
   object { QMap_Obj_Sail pigment { color rgb <1, 0.97, 0.85> } }
   finish { Cartoon }
   rotate <0, 0, 4 * sin(2 * pi * T)>
   translate <-1.8, -0.15 + 0.08 * sin(2 * pi * T), 1>
}

// the island and its snowman (in a hot sun: he is drawn anyway)
sphere { 0, 1 scale <2.2, 0.6, 1.4> translate <3, 0, 3.5>
   pigment { color rgb <0.95, 0.8, 0.35> } finish { Cartoon } }
object { QMap_Snowman(texture { pigment { color rgb 1 } finish { Cartoon } },
                      texture { pigment { color rgb 0.12 } finish { Cartoon } })
   scale 0.7 rotate <0, -20, 0> translate <3, 0.45, 3.5> }
// a palm tree: a bent trunk and a crown of leaves
union {
   sphere_sweep { cubic_spline 4, <0, -0.5, 0>, 0.12, <0, 0, 0>, 0.12, <0.4, 2, 0>, 0.08, <1, 3, 0>, 0.08
      pigment { color rgb <0.55, 0.35, 0.15> } }
   #local Leaf = 0;
   #while (Leaf < 6)
      sphere { 0, 1 scale <0.9, 0.08, 0.3> translate <0.8, 0, 0> rotate <0, Leaf * 60, -15>
               translate <0.4, 2, 0> pigment { color rgb <0.2, 0.7, 0.2> } }
      #local Leaf = Leaf + 1;
   #end
   finish { Cartoon }
   translate <1.6, 0.4, 3.7>
}
