// Fig. 11 of Hall 1999: "A still life drawn with cross-hatch marks, intended to resemble
// a disciplined pen-and-ink style." Black ink on white paper (C_in black, C_out white):
// the density of the marks shows both shade and tone, so naturally dark objects are drawn
// darker; the bottle is transparent (its glass is refracting, and the objects seen through
// it are drawn too, since refracted views of Q-mapped objects are Q-mapped).
// CSG models from qmap_objects.inc: bottle, crate, ball, table, wall.
//
// Legibility: the wall is a mid grey and the glass tinted, so that at 400x300 the bottle
// reads as a pale, highlighted shape against a hatched wall, and the table top has the
// darkest tone under the objects' shadows.
//
// Render: povray-qmap +Ifig11_still_life.pov +W640 +H480
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig11_still_life.pov +Ofig11_still_life.png +W640 +H480
//
// For the picture test (tests/render/figures_test.cpp), Declare=Fig11_Variant=N:
// 1 photoreal (the same scene without the drawing), 2 each object in a flat colour of
// its own (table red, crate green, ball blue, wall white, bottle black).
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <1.2, 2.6, -6.2> look_at <0, 0.8, 0> angle 40
         right x * image_width / image_height }
light_source { <-6, 9, -5> color rgb 1 }
light_source { <6, 4, -8> color rgb 0.2 shadowless }
background { color rgb 1 }

#declare Pen =
   qmap {
      scale 0.045
      translate <0.011, 0.013, 0.017>   // keep slab planes off the flat faces (see docs/styles.md)
      gap 1  gap_base 1.45  gap_bands 5
      width 0.34  width_base 1.3  width_bands 5   // darker: wider lines as well as closer
      marks { QM_MARK_CROSS_HATCH, "00111111", "00111111", "00001111", "00000000" }
      in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
   }
#ifndef (Fig11_Variant) #declare Fig11_Variant = 0; #end
#if (Fig11_Variant = 1)
   #declare Pen = qmap { QMap_Photoreal }
#end
// Lines (docs/qmap-reference.md section 14): profiles heavier than creases,
// as on the paper's crate; Declare=Lines=0 leaves them out, and the test
// variants (Fig11_Variant 1 and 2) draw none.
#ifndef (Lines) #declare Lines = (Fig11_Variant = 0); #end
#declare Ink_Lines = finish {
  #if (Lines) lines {
    profile  { width 0.0045 }
    inner    { width 0.003 angle 50 }
    boundary { width 0.003 }
  } #end
}
#declare Drawn = finish { Ink_Lines ambient 0.08 diffuse 0.85 qmap { Pen } }
#macro Look(Flat_Colour, Pigment, Finish)
   #if (Fig11_Variant = 2)
      pigment { color Flat_Colour } finish { ambient 1 diffuse 0 }
   #else
      pigment { Pigment } finish { Finish }
   #end
#end

object { QMap_Obj_Table Look(rgb <1, 0, 0>, color rgb <0.6, 0.45, 0.3>, Drawn) }
object { QMap_Obj_Crate rotate <0, 30, 0> translate <1.3, 0, 0.4>
   Look(rgb <0, 1, 0>, color rgb <0.4, 0.27, 0.15>, Drawn) }
object { QMap_Obj_Ball translate <0.2, 0, -1>
   Look(rgb <0, 0, 1>, color rgb <0.8, 0.8, 0.85>, Drawn) }
// the transparent bottle: the same pen on its glass, the view through it refracted
object { QMap_Obj_Bottle translate <-1, 0, 0>
   #if (Fig11_Variant = 2)
      pigment { color rgb 0 } finish { ambient 1 diffuse 0 }
   #else
      pigment { color rgbf <0.8, 0.95, 0.85, 0.75> }
      finish { Ink_Lines ambient 0.05 diffuse 0.3 specular 0.8 roughness 0.005 qmap { Pen } }
      interior { ior 1.3 }
   #end
}
object { QMap_Obj_Wall translate <0, -2.2, 2> Look(rgb 1, color rgb 0.62, Drawn) }
