// Fig. 6 of Hall 1999: "The transform from object to Q-map coordinates comprises an affine
// map (top left), a random squiggle (top middle), and a multi-valued transform (top right).
// Their combined effect is to create a surface texture which appears squiggly and broken,
// but the logical texture remains Cartesian."
// Three panels, one slab set of parallel lines each, the stages added left to right:
//  1. M: the affine map (rotate 45, scale): straight lines at 45 degrees;
//  2. M then R: the random squiggle (Eq. 5, 6) bends the same lines;
//  3. M, R then N: the multi-valued fracture (Eq. 7) cuts the plane into rotated boxes,
//     leaving blank cracks where no box reaches and overlaps where two do.
//
// Layout (used by the picture test tests/render/figures_test.cpp): orthographic camera
// 7.2 x 2.4 units; panel I (0..2) is the square of half-size 1 centred at <-2.4 + 2.4 I, 0.1>;
// its labels lie below y = -0.95.
//
// Render: povray-qmap +Ifig06_transform_stages.pov +W720 +H240
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig06_transform_stages.pov +Ofig06_transform_stages.png +W720 +H240
#version 3.7;
#include "qmap.inc"

global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 7.2 * x up 2.4 * y }
background { color rgb 1 }

#declare Affine = transform { scale 0.06 rotate 45 * z }
#macro Stage_Q(Squiggle, Fracture)
   qmap {
      transform { Affine }
      #if (Squiggle)
         squiggle { amplitude 0.9 wavelength 6
                    amplitude_noise { range <0.5, 1> samples 4 period 8 seed 3 } }
      #end
      #if (Fracture)
         fracture { angle 25 period 24 samples 2 seed 7 }
      #end
      slab_set { normal y }
      gap 1  width 0.35
      marks { "01" }
      in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
   }
#end

#declare Names = array[3] { "affine M", "+ squiggle R", "+ multi-valued N" }
#for (I, 0, 2)
   #declare Centre = <-2.4 + 2.4 * I, 0.1, 0>;
   box { <-1, -1, 0>, <1, 1, 0.1>
      pigment { color rgb 1 }
      finish { ambient 1 diffuse 0 Stage_Q((I >= 1), (I >= 2)) }
      translate Centre }
   box { <-1.03, -1.03, 0.05>, <1.03, 1.03, 0.2> translate Centre
         pigment { color rgb 0.6 } finish { ambient 1 diffuse 0 } }
   text { ttf "cyrvetic.ttf" Names[I] 0.02, 0 scale 0.14 translate Centre + <-1, -1.2, 0>
          pigment { color rgb 0 } finish { ambient 1 diffuse 0 } }
#end
