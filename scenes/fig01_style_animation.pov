// Fig. 1 of Hall 1999: "Q-maps used to animate style: photorealistic cues grow over Venus
// and into the drawn lines." A vase (the mesh2 vase1 of POV-Ray's sample scenes stands in
// for Venus) starts photoreal (clock = 0) and ends as an ink drawing (clock = 1).
//
// Render the animation (24 frames, 320x320), from scenes/ (elsewhere add +I<this file>):
//   povray-qmap fig01_style_animation.ini
// One still (the middle frame):
//   povray-qmap +Ifig01_style_animation.pov +K0.5 +W320 +H320
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig01_style_animation.pov +Ofig01_style_animation.png +K0.5 +W320 +H320
//
// How: a stack of two Q-maps on the vase.
//  1. The drawing: the blend (qmap { blend A, B, T }, docs/qmap-reference.md section 8.1)
//     of two Q-maps of one parametric space, "Photo" (hairlines of fully transparent ink and
//     paper: L shows through) and "Drawn" (opaque ink on paper, wide lines), at Fade = the
//     clock: width, ink and paper colours and their opacities are interpolated, and the mark
//     expression (a discrete item) switches from Photo's to Drawn's at Fade = 1/2, while the
//     ink is half strength; at clock = 1 this is plain ink on paper.
//  2. The region the drawing has reached: one slab set (normal y, one huge slab about
//     the vase's waist) whose width grows with the clock until 0.85. Inside it the drawing
//     passes through (B_ALONE, B_ALONE); outside it restore_light brings L back. So the drawn
//     lines spread from the waist of the vase to its lip and foot while their ink is still
//     gathering: at clock 0.5 the front is half way and the ink half strength.
//
// For the picture test (tests/render/figures_test.cpp), Declare=Fig01_Mask=1 draws the
// reached region in opaque black (the drawing at full ink, its marks every point), so that the
// front's position can be read at any clock.
#version 3.7;
#include "qmap_styles.inc"

global_settings { assumed_gamma 1.0 }

#declare T = clock;                                   // 0 .. 1
#declare Grow = min(1, T / 0.85);                     // the drawn region: full by T = 0.85
#declare Fade = T;                                    // the blend from Photo to Drawn
#ifndef (Fig01_Mask) #declare Fig01_Mask = 0; #end

camera { location <0, 1.4, -5.2> look_at <0, 0.25, 0> angle 36
         right x * image_width / image_height }
light_source { <-5, 7, -6> color rgb 1 }
light_source { <6, 2, -5> color rgb 0.3 shadowless }
background { color rgb <0.55, 0.62, 0.7> }

#declare Photo =
   qmap {
      scale 0.035
      gap 1  gap_base 1.5  gap_bands 4
      width 0.04
      marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", "00001111" }
      in  { color rgbt <0.05, 0.04, 0.03, 1>  operators QM_A_OVER_B, QM_A_ALONE }
      out { color rgbt <1, 0.98, 0.92, 1>     operators QM_A_OVER_B, QM_A_ALONE }
   }
#declare Drawn =
   qmap {
      Photo
      width 0.3
      marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", "00000000" }
      in  { color rgb <0.05, 0.04, 0.03> }
      out { color rgb <1, 0.98, 0.92> }
   }
#if (Fig01_Mask)
   #declare Drawing = qmap { marks { "11111111" } in { color rgb 0  operators QM_A_ALONE, QM_A_ALONE } }
#else
   #declare Drawing = qmap { blend Photo, Drawn, Fade }
#end
#declare Reach =
   qmap {
      slab_set { normal y origin <0, 0.3, 0> gap 100 width 0.001 + 2.7 * Grow }
      width_adjust off
      marks { QM_MARK1_SET0 }
      in  { operators QM_B_ALONE, QM_B_ALONE }
      out { restore_light on  operators QM_B_ALONE, QM_A_ALONE }
   }

// vase1.inc gives every face the texture wm_vase1_auv; declare it as the Q-mapped one.
#declare wm_vase1_auv =
   texture {
      pigment { color rgb <0.85, 0.62, 0.45> }
      finish { ambient 0.1 diffuse 0.75 specular 0.4 roughness 0.02 qmap { Drawing } qmap { Reach } }
   }
#if (file_exists("vase1.inc"))                 // POV-Ray's sample mesh: the library path,
   #include "vase1.inc"
#else                                          // else where Debian's povray-examples has it
   #include "/usr/share/doc/povray/examples/camera/mesh_camera/vase1.inc"
#end
object { vase1 rotate <0, 20, 0> }

// the stand: stays photoreal, for comparison
cylinder { <0, -1.05, 0>, <0, -0.96, 0>, 1.4
   pigment { color rgb 0.35 } finish { QMap_F_Photoreal }
}
plane { y, -1.05 pigment { checker color rgb 0.5 color rgb 0.6 } finish { ambient 0.3 } }
