// Fig. 14 of Hall 1999, the marble Venus "whose white and photoreal marks swap figure and
// ground between dark and light". The statue is a marble bust: CGAL's nefertiti.off (CC0,
// Debian package libcgal-demo; a face mask of 299 vertices, smoothed by qmap-mesh) on a
// plinth. One Q-map draws veins over it -- thin (width 0.14 of a gap, the gap 0.28 units),
// irregular (the squiggle's amplitude and wavelength vary, a fracture breaks them) and of a
// pale stone colour (rgb <0.9, 0.89, 0.87>) rather than white, so that they read as marble,
// not as stripes -- and its in and out colours change with the intensity I through operator
// bands (docs/qmap-reference.md section 5.7, `operators
// { <O1, O2>, .. }`, two bands split at I = 0.5):
//   dark  (I < 0.5):  in = pale ink (Z alone), out = the lit marble (L): light marks on a
//                     dark ground;
//   light (I >= 0.5): in = the lit marble (L), out = pale paper (Z alone): dark marks on
//                     a light ground.
// The model has no colour per band as such, but it needs none: both `in` and `out` take
// the pale colour, and the operator pair of each band chooses between that colour and L.
//
// The build writes nefertiti.inc to build/scenes/meshes (scenes/CMakeLists.txt), a folder on
// povray-qmap's library path (an installed povray-qmap has it beside qmap.inc), so from any
// folder:
//   povray-qmap +Ifig14_venus_mesh.pov +W320 +H400
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_venus_mesh.pov +Ofig14_venus_mesh.png +W320 +H400
//
// Declare=Venus_Test=N for tests/render/figures_test.cpp (colours only, never the texture G):
// 1 the mask (in black, out white, the light unchanged), 2 photoreal (L everywhere on the
// marble), both on a green background; 0 (default) the figure.
#version 3.7;
#include "qmap.inc"
#if (!file_exists("nefertiti.inc"))
   #error "fig14_venus_mesh.pov: no nefertiti.inc on the library path; the build makes it (cmake --build <build>), or add +L<its folder>\n"
#end
#include "nefertiti.inc"

#ifndef (Venus_Test) #declare Venus_Test = 0; #end
#if (Venus_Test != 0 & Venus_Test != 1 & Venus_Test != 2)
   #error concat("fig14_venus_mesh.pov: Venus_Test is ", str(Venus_Test, 0, 3), "; allowed: 0, 1, 2\n")
#end

global_settings { assumed_gamma 1.0 }
camera { location <-2.5, 0.8, -11> look_at <0, -0.9, 0> angle 33
         right x * image_width / image_height }
light_source { <-12, 7, -4> color rgb 1.3 }
light_source { <8, -2, -10> color rgb 0.12 shadowless }
background { color #if (Venus_Test = 0) rgb <0.55, 0.6, 0.68> #else rgb <0, 1, 0> #end }

// Marble: a pale stone with grey clouds (the photoreal colour D and, lit, L).
#declare Marble_Pigment = pigment {
   marble turbulence 0.8 scale 1.5
   color_map { [0 rgb <0.78, 0.77, 0.74>] [0.7 rgb <0.72, 0.72, 0.7>] [1 rgb <0.55, 0.55, 0.58>] }
}
#declare Venus_Marks = qmap {
   scale 0.28
   rotate <10, 0, 35>
   squiggle { amplitude 0.9 wavelength 6
              amplitude_noise  { range <0.2, 1.6> samples 5 period 9 seed 7 }
              wavelength_noise { range <0.6, 1.5> samples 5 period 9 seed 8 } }
   fracture { angle 20 period 9 samples 3 seed 9 }
   slab_set { normal y gap 1 width 0.14 }
   #switch (Venus_Test)
      #case (1)
         in  { color rgb 0 operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1 operators QM_A_ALONE, QM_A_ALONE }
      #break
      #case (2)
         in  { operators QM_B_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      #break
      #else
         // dark band first: <white, L> swap to <L, white>
         in  { color rgb <0.9, 0.89, 0.87> operators { <QM_A_ALONE, QM_A_ALONE>, <QM_B_ALONE, QM_A_ALONE> } }
         out { color rgb <0.9, 0.89, 0.87> operators { <QM_B_ALONE, QM_A_ALONE>, <QM_A_ALONE, QM_A_ALONE> } }
   #end
}
#declare Venus_Texture = texture {
   pigment { Marble_Pigment }
   finish { ambient 0.06 diffuse 0.8 qmap { Venus_Marks } }
}

// the bust: the mask is 4.9 high (y from -2.49 to 2.37) and faces +z; turned to the camera
object { Nefertiti texture { Venus_Texture } rotate <0, 180 + 20, 0> }
// the plinth: a neck stump and a block
union {
   cylinder { <0, -3.3, 0.5>, <0, -2.1, 0.5>, 0.9 }
   box { <-1.6, -4.4, -0.9>, <1.6, -3.3, 1.9> }
   texture { Venus_Texture }
}
