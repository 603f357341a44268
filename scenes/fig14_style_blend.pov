// Fig. 14 of Hall 1999, a gallery animation: one still life going from one library style to
// another, "because all Q-maps live in one parametric space". Every surface's Q-map is
// qmap { blend A, B, clock } (docs/qmap-reference.md section 8.1) of two styles of
// qmap_styles.inc: QMap_Cross_Hatch (black cross-hatching on white) at clock 0 and
// QMap_Pen_And_Ink (sepia wobbly pen lines on cream) at clock 1. Gap, width, squiggle, the
// colours and the screen-stable gap are interpolated; the mark expressions (discrete) switch
// at clock 1/2. At clock 0 and 1 the picture is the first and the second style exactly.
//
// Render the animation (24 frames, 320x240), from scenes/ (elsewhere add +I<this file>):
//   povray-qmap fig14_style_blend.ini
// One still (the middle frame):
//   povray-qmap +Ifig14_style_blend.pov +K0.5 +W640 +H480
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_style_blend.pov +Ofig14_style_blend.png +K0.5 +W640 +H480
#version 3.7;
#declare QMap_Style_Screen_Gap = 0;   // the marks fixed on the objects, Scale units apart
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 }

camera { location <0, 2.4, -7.5> look_at <0, 0.9, 0> angle 40
         right x * image_width / image_height }
light_source { <-6, 9, -6> color rgb 1 }
light_source { <6, 3, -7> color rgb 0.2 shadowless }
background { color rgb 1 }

// the two styles, and the blend at the clock
#declare Style_A = QMap_Cross_Hatch(0.25, rgb 0, 0.05)
#declare Style_B = QMap_Pen_And_Ink(rgb <0.18, 0.1, 0.04>, rgb <1, 0.97, 0.88>, 0.05)
#macro Blended(Scale)
   finish { ambient 0.1 diffuse 0.8 qmap { blend Style_A, Style_B, clock  scale Scale
                                        translate <0.011, 0.013, 0.017> } }   // slab planes off the flat faces
#end

object { QMap_Obj_Bottle scale 1.1 translate <-1.3, 0, 0.3> pigment { color rgb <0.4, 0.7, 0.45> } Blended(1) }
object { QMap_Obj_Ball scale 2.2 translate <1.0, 0, -0.4> pigment { color rgb <0.9, 0.5, 0.3> } Blended(1) }
box { <-0.2, 0, 0.6>, <0.6, 0.8, 1.4> rotate y * 25 pigment { color rgb 0.6 } Blended(1) }
plane { y, 0 pigment { color rgb <0.93, 0.91, 0.86> } finish { ambient 0.45 diffuse 0.5 } }  // a plain paper table top
plane { z, 3 pigment { color rgb 0.95 } Blended(1.5) }
