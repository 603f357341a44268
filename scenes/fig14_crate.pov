// Fig. 14 of Hall 1999, the crate: "profile" and "inner" edges drawn differently. The
// crate's silhouette is a heavy line, its creases (plank grooves, corner posts) a light
// one, over a cross-hatched drawing of the same CSG model. The lines are the ray
// tracer's own (docs/qmap-reference.md section 14), so they follow the model from any
// camera, with no edge extraction.
//
// Render: povray-qmap +Ifig14_crate.pov +W400 +H300
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_crate.pov +Ofig14_crate.png +W400 +H300
//
// For the picture test (tests/render/figures_test.cpp), Declare=Fig14_Crate_Test=1 draws
// the profile pure red and the inner lines pure blue over a plain white model, with the
// same widths.
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

#ifndef (Fig14_Crate_Test) #declare Fig14_Crate_Test = 0; #end

global_settings { assumed_gamma 1.0 }
camera { location <1.6, 1.5, -2.4> look_at <0, 0.42, 0> angle 40
         right x * image_width / image_height }
light_source { <-4, 6, -5> color rgb 1 }
light_source { <5, 3, -6> color rgb 0.25 shadowless }
background { color rgb 1 }

#if (Fig14_Crate_Test)
   #declare Profile_Colour = rgb <1, 0, 0>;
   #declare Inner_Colour = rgb <0, 0, 1>;
#else
   #declare Profile_Colour = rgb 0;
   #declare Inner_Colour = rgb 0.3;
#end

#declare Crate_Lines = finish {
   lines {
      profile { width 0.007 color Profile_Colour }   // heavy: the silhouette
      inner   { width 0.0025 color Inner_Colour angle 40 }  // light: the creases
      boundary off
   }
}

object { QMap_Obj_Crate
   pigment { color rgb <0.62, 0.45, 0.28> }
   #if (Fig14_Crate_Test)
      finish { Crate_Lines ambient 1 diffuse 0 }       // white paper, lines only
      pigment { color rgb 1 }
   #else
      finish { Crate_Lines ambient 0.1 diffuse 0.8
               qmap { QMap_Cross_Hatch_Block(0.15, rgb 0) scale 0.05 rotate <35, 45, 0> } }
   #end
}
