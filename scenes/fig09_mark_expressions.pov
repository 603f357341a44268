// Fig. 9 of Hall 1999: "Mark expressions effect the visual appearance of marks made."
// Two slab sets (A: horizontal slabs, normal y; B: vertical slabs, normal x) combined by
// the 8 mark expressions of the figure's table: nothing, A and B, just A, just B, A nor B,
// A or B, A nor B or just A, ... Each tile is one 4-character mark expression (character r
// is the status for r = In_A + 2 In_B), labelled with its string and its meaning.
// The last row repeats the idea with intensity: the marks list is indexed by light
// intensity, so one sphere shows four expressions from dark to light.
//
// Render: povray-qmap +Ifig09_mark_expressions.pov +W800 +H600 +A0.3
#version 3.7;
#include "qmap_styles.inc"

global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8 * x up 6 * y }
light_source { <-4, 6, -10> color rgb 1 }
background { color rgb 1 }

#declare Marks = array[8] { "0000", "0001", "0101", "0011", "1000", "0111", "1101", "1011" }
#declare Labels = array[8] { "nothing", "A and B", "just A", "just B",
                             "A nor B", "A or B", "nor / just A", "nor / just B" }

#macro Tile_Finish(Mark)
   finish {
      ambient 1 diffuse 0
      qmap {
         scale 0.12
         slab_set { normal y }           // set A: bit 0 of r
         slab_set { normal x }           // set B: bit 1 of r
         gap 1  width 0.45
         marks { Mark }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end

#declare I = 0;
#while (I < 8)
   #declare Col = mod(I, 4);
   #declare Row = div(I, 4);
   #declare Centre = <-3 + Col * 2, 1.9 - Row * 2.2, 0>;
   box { <-0.8, -0.8, 0>, <0.8, 0.8, 0.1> pigment { color rgb 1 } Tile_Finish(Marks[I])
         translate Centre }
   text { ttf "cyrvetic.ttf" concat(Marks[I], "  ", Labels[I]) 0.02, 0
          scale 0.2 translate Centre + <-0.8, -1.05, 0> pigment { color rgb 0 } finish { ambient 1 diffuse 0 } }
   #declare I = I + 1;
#end

// intensity-indexed mark expressions on a sphere (H = {"0111", "0101", "0001", "0000"})
sphere { <0, -2.45, 0>, 0.5 scale <6, 1, 1>
   pigment { color rgb 0.9 }
   finish {
      ambient 0.05 diffuse 0.95
      qmap {
         scale 0.07
         slab_set { normal y }
         slab_set { normal x }
         width_adjust off
         gap 1  width 0.4
         marks { "0111", "0101", "0001", "0000" }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
}
