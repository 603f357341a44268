// Fig. 5 of Hall 1999: "Q-mapping applied to a voxel volume in a visualisation
// application, showing three sets of orthogonal slabs" (the slabs are three voxels thick
// and their middle voxel is black, to give a nonphotorealistic shape cue).
// The volume is POV-Ray's sample voxel file spiral.df3 (a 3-D spiral), drawn as an
// isosurface of its density (interpolated df3 pattern). Its surface carries two Q-maps:
//  1. three orthogonal slab sets, each 3 voxels wide, picked out in translucent white
//     over the lit colour (the planes through the volume);
//  2. the same sets one voxel wide, in black: the middle voxel of each slab.
// The voxel grid is the Q-map frame: `scale 1/Voxels` makes one Q-map unit one voxel.
//
// spiral.df3 is found through the library path: it ships in POV-Ray's include directory
// (/usr/share/povray-3.7/include, already on the default Library_Path of povray.ini); on
// another system add +L<dir holding spiral.df3>.
// Render: povray-qmap +Ifig05_voxel_slabs.pov +W480 +H480
#version 3.7;
#include "qmap_styles.inc"

global_settings { assumed_gamma 1.0 }

camera { location <1.6, 1.4, -2.2> look_at <0.5, 0.45, 0.5> angle 42
         right x * image_width / image_height }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 2, -3> color rgb 0.3 shadowless }
background { color rgb <0.92, 0.92, 0.88> }

#declare Voxels = 64;           // spiral.df3 is 64 x 64 x 64 voxels over the unit cube
#declare Slab_Gap = 8;          // a slab every 8 voxels

#declare F_Density = function { pattern { density_file df3 "spiral.df3" interpolate 1 } }

isosurface {
   function { 0.12 - F_Density(x, y, z) }
   contained_by { box { <0, 0, 0>, <1, 1, 1> } }
   max_gradient 40
   accuracy 0.002
   open
   pigment { color rgb <0.95, 0.55, 0.25> }
   finish {
      ambient 0.12 diffuse 0.75 specular 0.3 roughness 0.02
      qmap {                                  // slabs three voxels thick: pale planes
         scale 1 / Voxels
         translate 0.5 / Voxels
         width_adjust off
         gap Slab_Gap  width 3
         marks { QM_MARK_CROSS_HATCH }
         in  { color rgbt <1, 1, 1, 0.4>  operators QM_A_OVER_B, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      }
      qmap {                                  // and their middle voxel black
         scale 1 / Voxels
         translate 0.5 / Voxels
         width_adjust off
         gap Slab_Gap  width 1
         marks { QM_MARK_CROSS_HATCH }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_B_ALONE }
      }
   }
}
// the volume's bounding box as thin rods, for orientation
#declare Rod = cylinder { 0, x, 0.004 }
union {
   object { Rod } object { Rod translate y } object { Rod translate z } object { Rod translate <0, 1, 1> }
   object { Rod rotate <0, 0, 90> } object { Rod rotate <0, 0, 90> translate x }
   object { Rod rotate <0, 0, 90> translate z } object { Rod rotate <0, 0, 90> translate <1, 0, 1> }
   object { Rod rotate <0, -90, 0> } object { Rod rotate <0, -90, 0> translate x }
   object { Rod rotate <0, -90, 0> translate y } object { Rod rotate <0, -90, 0> translate <1, 1, 0> }
   pigment { color rgb 0.3 }
}
