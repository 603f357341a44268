// Fig. 9 of Hall 1999: "Mark expressions effect the visual appearance of marks made. They
// can be selected on the basis of light intensity."
// Two slab sets, A (horizontal slabs, normal y) and B (vertical slabs, normal x), and the
// eight mark expressions of the figure's table. Character r of a string is the in/out
// status for r = In_A + 2 In_B (docs/qmap-reference.md, section 5.6), so the characters
// are, left to right: "in neither", "just A", "just B", "A and B". Every string of the
// figure has b(A and B) = 0; the other eight of the 16 are their inverses. In = black ink.
//
//   0000 nothing            1000 A nor B
//   0100 just A             0010 just B
//   1100 A nor B or just A  1010 A nor B or just B
//   0110 just A or just B   1110 A nand B
//
// The strip at the bottom selects the expression by light intensity (darkest first,
// H = {"1110", "1100", "1000", "0000"}): the ellipsoid, lit from the upper left, goes
// from "A nand B" in its shadow to "nothing" at its highlight.
//
// Layout (used by the picture test tests/render/figures_test.cpp): orthographic camera
// 8 x 6 units; tile I (0..7) is the square of half-size 0.8 centred at
// <-3 + 2 mod(I, 4), 1.9 - 2.2 div(I, 4)>; slabs: scale 0.12, gap 1, width 0.45, the
// slab planes through each tile's centre.
//
// Render: povray-qmap +Ifig09_mark_expressions.pov +W800 +H600
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig09_mark_expressions.pov +Ofig09_mark_expressions.png +W800 +H600
#version 3.7;
#include "qmap_styles.inc"

global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 8 * x up 6 * y }
light_source { <-4, 6, -10> color rgb 1 }
background { color rgb 1 }

#declare Marks  = array[8] { "0000", "1000", "0100", "0010", "1100", "1010", "0110", "1110" }
#declare Labels = array[8] { "nothing", "A nor B", "just A", "just B",
                             "A nor B or just A", "A nor B or just B",
                             "just A or just B", "A nand B" }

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

#for (I, 0, 7)
   #declare Centre = <-3 + 2 * mod(I, 4), 1.9 - 2.2 * div(I, 4), 0>;
   box { <-0.8, -0.8, 0>, <0.8, 0.8, 0.1> pigment { color rgb 1 } Tile_Finish(Marks[I])
         translate Centre }
   // a thin frame, so that the tiles drawn mostly white still read as tiles
   box { <-0.83, -0.83, 0.05>, <0.83, 0.83, 0.2> translate Centre
         pigment { color rgb 0.6 } finish { ambient 1 diffuse 0 } }
   text { ttf "cyrvetic.ttf" Marks[I] 0.02, 0
          scale 0.22 translate Centre + <-0.8, -1.04, 0>
          pigment { color rgb 0 } finish { ambient 1 diffuse 0 } }
   text { ttf "cyrvetic.ttf" Labels[I] 0.02, 0
          scale 0.17 translate Centre + <-0.15, -1.04, 0>
          pigment { color rgb 0.25 } finish { ambient 1 diffuse 0 } }
#end

// mark expressions selected by intensity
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
         marks { "1110", "1100", "1000", "0000" }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
}
