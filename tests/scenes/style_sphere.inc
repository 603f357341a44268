// The reference sphere every style of qmap_styles.inc is tested on (tests/scenes).
// Usage: #declare Style_Finish = QMap_F_<Name>; #include "style_sphere.inc"
//   Style_Finish   the finish under test (required)
// The same setting as one cell of scenes/gallery/contact_sheet.pov: a sphere of radius 1
// with an orange pigment, a key light from the upper left, a fill light, and a grey
// checkered backdrop that shows through the holes of cut-away styles.
#version 3.7;
#ifndef(Style_Finish)
   #error "style_sphere.inc: declare Style_Finish (a finish) before including it\n"
#end
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 angle 27 right x * image_width / image_height }
light_source { <-6, 7, -8> color rgb 0.9 }
light_source { <8, -2, -6> color rgb 0.2 shadowless }
background { color rgb 1 }
plane { z, 2.5
   pigment { checker color rgb 0.75 color rgb 0.9 scale 0.5 }
   finish { ambient 0.6 diffuse 0.4 }
}
sphere { 0, 1
   pigment { color rgb <0.95, 0.55, 0.3> }
   finish { Style_Finish }
}
