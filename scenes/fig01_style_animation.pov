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
//  1. The drawing: ink and paper are laid over the lit colour L (A_OVER_B) with opacity
//     rising with the clock, while the line width grows from 0 and the mark expression
//     gains directions; at clock = 1 this is plain ink on paper.
//  2. The region the drawing has reached: one slab set (normal y, one huge slab about
//     the vase's waist) whose width grows with the clock. Inside it the drawing passes
//     through (B_ALONE, B_ALONE); outside it restore_light brings L back. So the drawn
//     lines spread from the waist of the vase to its lip and foot as the clock runs.
#version 3.7;
#include "qmap_styles.inc"

global_settings { assumed_gamma 1.0 }

#declare T = clock;                                   // 0 .. 1
#declare Grow = min(1, T * 1.6);                      // the drawn region: full by T = 0.625
#declare Fade = min(1, max(0, T * 1.3 - 0.15));       // opacity of ink and paper

camera { location <0, 1.4, -5.2> look_at <0, 0.25, 0> angle 36
         right x * image_width / image_height }
light_source { <-5, 7, -6> color rgb 1 }
light_source { <6, 2, -5> color rgb 0.3 shadowless }
background { color rgb <0.55, 0.62, 0.7> }

#declare Drawing =
   qmap {
      scale 0.035
      gap 1  gap_base 1.5  gap_bands 4
      width 0.04 + 0.26 * Fade
      marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", #if (Fade > 0.5) "00000000" #else "00001111" #end }
      in  { color rgbt <0.05, 0.04, 0.03, 1 - Fade>  operators QM_A_OVER_B, QM_A_ALONE }
      out { color rgbt <1, 0.98, 0.92, 1 - Fade>     operators QM_A_OVER_B, QM_A_ALONE }
   }
#declare Reach =
   qmap {
      slab_set { normal y origin <0, 0.3, 0> gap 100 width 0.001 + 3.6 * Grow }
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
