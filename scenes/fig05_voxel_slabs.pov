// Fig. 5 of Hall 1999: "Q-mapping applied to a voxel volume in a visualisation
// application, showing three sets of orthogonal slabs" (section 3.1: the slabs are three
// voxels thick and the middle voxels are coloured black).
//
// The volume is CGAL's skull CT, skull_2.9.inr (64 x 64 x 64 float voxels, CC0, Debian
// package libcgal-demo), drawn voxel by voxel: the build turns the voxels at or above 2.9
// into their boundary faces (a cuberille) with
//   qmap-mesh --volume skull_2.9.inr --iso 2.9 -o skull_voxels.inc --name Skull_Voxels
// into build/scenes/meshes (scenes/CMakeLists.txt), a folder on povray-qmap's library path
// (an installed povray-qmap has it beside qmap.inc). Units: one POV-Ray unit is one voxel;
// voxel (i, j, k) is the box [i, i+1) x [j, j+1) x [k, k+1).
//
// The voxels carry two Q-maps, both with slab sets of normals x, y and z, a slab every
// Slab_Gap voxels, and the planes on voxel centres (translate 0.5 + Slab_Offset):
//  1. slabs 3 voxels wide: inside them the lit bone colour, outside a pale veil (60% white
//     over the lit colour), so the planes through the volume are picked out;
//  2. slabs 1 voxel wide in black: the middle voxel of each slab.
// A point is in a set's slab iff the voxel's centre is, so a slab covers whole voxels. A face
// lies on the plane between two voxels, where the slab edge may also lie; to sample the face's
// own voxel, each face direction (qmap-mesh's six meshes Skull_Voxels_XNeg ... _ZPos) gets its
// Q-maps moved half a voxel along its outward normal, into the voxel. Every face then samples
// its voxel's centre plane for the set normal to it and the voxel's interior for the two sets
// parallel to it; the slab edges fall on the faces' edges.
//
// filter off: the marks are exactly voxel-sized and their edges lie on the mesh's own edges,
// so there is nothing to anti-alias inside a face; a box filter over the pixel footprint
// (filter on) would instead grey the slab voxels next to every slab edge seen at a slant.
// The figure is the paper's binary in/out test, voxel by voxel.
//
// Fig05_Axis (Declare=Fig05_Axis=N) is for tests/render/figures_test.cpp: 1, 2, 3 keep only
// the slab set of normal x, y or z and look along +that axis with an orthographic camera,
// 4 pixels per voxel (render 256 x 256). 0 (default) is the figure.
//
// Render (from any folder): povray-qmap +Ifig05_voxel_slabs.pov +W320 +H240
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig05_voxel_slabs.pov +Ofig05_voxel_slabs.png +W320 +H240
#version 3.7;
#include "qmap.inc"
#if (!file_exists("skull_voxels.inc"))
   #error "fig05_voxel_slabs.pov: no skull_voxels.inc on the library path; the build makes it (cmake --build <build>), or add +L<its folder>\n"
#end
#include "skull_voxels.inc"

#ifndef (Fig05_Axis) #declare Fig05_Axis = 0; #end

global_settings { assumed_gamma 1.0 }

#declare Slab_Gap = 16;         // a slab every 16 voxels ...
#declare Slab_Offset = 8;       // ... centred on the voxels 8, 24, 40 and 56 of each axis
#declare C = Skull_Voxels_Size / 2;

#if (Fig05_Axis = 0)
   camera { location C + <-75, 25, 110> look_at C + <0, -2, 0> angle 38
            right x * image_width / image_height }
#else
   #declare A = array[3] { x, y, z };
   #declare View = A[Fig05_Axis - 1];
   #declare Across = A[mod(Fig05_Axis, 3)];          // image columns
   #declare Up = A[mod(Fig05_Axis + 1, 3)];          // image rows
   camera { orthographic location C - 100 * View direction View
            right Across * Skull_Voxels_Size.x up Up * Skull_Voxels_Size.x }
#end
light_source { C + <-120, 160, 140> color rgb 1 }
light_source { C + <100, 40, 120> color rgb 0.35 shadowless }
background { color rgb <0.50, 0.56, 0.64> }

// The slab sets: x, y and z, or the one of the test view.
#macro Sets()
   #if (Fig05_Axis = 0)
      slab_set { normal x } slab_set { normal y } slab_set { normal z }
      marks { QM_MARK_CROSS_HATCH }
   #else
      slab_set { normal View } marks { "01" }
   #end
#end

// The texture of the faces whose outward normal is N.
#macro Voxel_Texture(N)
   texture {
      pigment { color rgb <0.85, 0.55, 0.30> }
      finish {
         ambient 0.2 diffuse 0.75
         qmap {                               // slabs three voxels thick, lit; the rest pale
            translate 0.5 + Slab_Offset + 0.5 * N
            width_adjust off  filter off
            gap Slab_Gap  width 3
            Sets()
            in  { operators QM_B_ALONE, QM_A_ALONE }
            out { color rgbt <1, 1, 1, 0.4>  operators QM_A_OVER_B, QM_A_ALONE }
         }
         qmap {                               // and their middle voxel black
            translate 0.5 + Slab_Offset + 0.5 * N
            width_adjust off  filter off
            gap Slab_Gap  width 1
            Sets()
            in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
            out { operators QM_B_ALONE, QM_B_ALONE }
         }
      }
   }
#end

union {
   object { Skull_Voxels_XNeg Voxel_Texture(-x) }
   object { Skull_Voxels_XPos Voxel_Texture(x) }
   object { Skull_Voxels_YNeg Voxel_Texture(-y) }
   object { Skull_Voxels_YPos Voxel_Texture(y) }
   object { Skull_Voxels_ZNeg Voxel_Texture(-z) }
   object { Skull_Voxels_ZPos Voxel_Texture(z) }
   #if (Fig05_Axis = 0)
      // the CT's head is along +z, facing -y, its voxels 3.94 x 3.94 x 3.65 mm: stand it up,
      // facing +z (toward the camera), with its true proportions. The Q-maps move with the
      // object, so the slabs stay on its voxels.
      translate -C scale <1, 1, 3.650790 / 3.943050> rotate -90 * x translate C
   #end
}
