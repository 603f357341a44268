// Screen-stable marks (docs/qmap-reference.md, section 5.9): a colonnade receding over
// about 25x in depth, its floor, columns and balls hatched by Q-maps with screen_gap, so
// that the far columns keep lines about as far apart on screen as the near ones while
// every line stays on its surface. The floor's lines across the view crowd toward the
// horizon into their tone, as in a perspective drawing (screen_foreshortening on, the
// default). Declare=QMS=0 draws the same Q-maps fixed to the objects alone, for comparison:
// their far marks turn grey and their near ones to wide stripes.
// Produces docs/images/screen_gallery.png (object-space | screen_gap):
//   cd scenes/gallery
//   povray-qmap +Iscreen_stable.pov Declare=QMS=0 +W640 +H360 +Oobject.png
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/gallery/screen_stable.pov +Oscreen_stable.png Declare=QMS=0 +W640 +H360
//   povray-qmap +Iscreen_stable.pov Declare=QMS=1 +W640 +H360 +Oscreen.png
//   oiiotool object.png screen.png --mosaic:pad=4 2x1 -o ../../docs/images/screen_gallery.png
// An animation walks down the colonnade (+KFI1 +KFF48: clock 0 to 1, the camera 6 units on):
// the marks stay on the stones, and lines appear between lines as they come near.
//   Declare=QMS=0|1   screen_gap off or on [1]
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (QMS) #declare QMS = 1; #end

#declare Walk = 6 * clock;
camera { location <0.9, 1.5, -5 + Walk> look_at <0, 1.1, 20 + Walk> angle 55 }
light_source { <-30, 40, -20> color rgb 1 }
light_source { <20, 10, -30> color rgb 0.25 shadowless }
background { color rgb 1 }

// Ink on paper: black in, white out; gap and width adapt to I (Eq. 8, 9) in 3 bands, so
// darker stone gets closer, wider lines.
#macro Stone_Qmap(Normal_A, Normal_B, Gap)
   qmap {
      slab_set { normal Normal_A }
      slab_set { normal Normal_B }
      gap Gap gap_base 0.75 gap_bands 3
      width Gap * 0.16 width_base 1.6 width_bands 3
      marks { "0001", "0111", "0111" }
      in { color rgb <0.07, 0.06, 0.05> } out { color rgb <1, 0.99, 0.96> }
      #if (QMS) screen_gap 0.016 #end
   }
#end

#declare Stone = finish { ambient 0.12 diffuse 0.8 Stone_Qmap(<1, 1, 0>, <-1, 1, 0>, 0.06)
                          lines { profile { width 0.0025 } } }
#declare Floor = finish { ambient 0.12 diffuse 0.8 Stone_Qmap(x, z, 0.25) }

plane { y, 0 pigment { color rgb 0.85 } finish { Floor } }
#for (I, 0, 11)
   #for (Side, -1, 1, 2)
      union {
         cylinder { 0, 2.2 * y, 0.28 }
         box { <-0.4, 2.2, -0.4>, <0.4, 2.35, 0.4> }
         sphere { 2.7 * y, 0.35 }
         pigment { color rgb 0.9 }
         finish { Stone }
         translate <Side * 1.6, 0, I * 3>
      }
   #end
#end
