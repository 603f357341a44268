// Fig. 2 of Hall 1999: "A scientific visualisation in which surface colour and shape cue
// have been separated." The colour of the surface shows a scalar field (a pigment function
// through a rainbow colour_map) and nothing else: it is the flat diffuse colour D, never
// shaded. The shape cue is black hatching (the sci-vis style, QMap_Sci_Vis): the darker
// the light, the denser the lines. The surface is an isosurface (a lumpy "molecule").
//
// Render: povray-qmap +Ifig02_scivis_isosurface.pov +W640 +H480
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig02_scivis_isosurface.pov +Ofig02_scivis_isosurface.png +W640 +H480
//
// For the picture test (tests/render/figures_test.cpp), Declare=Fig02_Variant=N renders the
// surface without its Q-map: 1 the flat field colour D (ambient 1, no light), 2 lit (the light
// L of the same finish, whose largest channel is the intensity I the hatching adapts to).
#version 3.7;
#include "qmap_styles.inc"
#ifndef (Fig02_Variant) #declare Fig02_Variant = 0; #end
#if (Fig02_Variant < 0 | Fig02_Variant > 2)
   #error concat("Fig02_Variant must be 0 (the figure), 1 or 2, not ", str(Fig02_Variant, 0, 3), "\n")
#end

global_settings { assumed_gamma 1.0 }

camera { location <0.8, 1.6, -4.6> look_at <0, -0.2, 0> angle 42
         right x * image_width / image_height }
light_source { <-6, 8, -6> color rgb 1 }
light_source { <5, -2, -6> color rgb 0.2 shadowless }
background { color rgb 1 }

// the surface: three fused blobs with a rippled skin
#declare F_Shape = function(x, y, z) {
   1.2
   - 1.0 * exp(-2.2 * ((x + 0.6) * (x + 0.6) + y * y + z * z))
   - 1.0 * exp(-2.2 * ((x - 0.6) * (x - 0.6) + (y - 0.3) * (y - 0.3) + z * z))
   - 0.8 * exp(-3.0 * (x * x + (y + 0.7) * (y + 0.7) + (z + 0.2) * (z + 0.2)))
   + 0.05 * sin(9 * x) * sin(9 * y) * sin(9 * z)
   - 0.55
}
// the scalar field shown as colour: a "potential" between two poles, in 0..1
#declare F_Field = function(x, y, z) {
   0.5 + 0.5 * (exp(-1.5 * ((x - 0.9) * (x - 0.9) + (y - 0.4) * (y - 0.4) + z * z))
              - exp(-1.5 * ((x + 0.9) * (x + 0.9) + (y + 0.3) * (y + 0.3) + z * z)))
}

isosurface {
   function { F_Shape(x, y, z) }
   contained_by { box { <-1.8, -1.6, -1.3>, <1.8, 1.4, 1.3> } }
   threshold 0
   max_gradient 4
   accuracy 0.001
   pigment {
      function { F_Field(x, y, z) }
      color_map {
         [0.00 color rgb <0.15, 0.2, 0.95>]
         [0.30 color rgb <0.1, 0.8, 0.95>]
         [0.50 color rgb <0.2, 0.9, 0.3>]
         [0.70 color rgb <1, 0.9, 0.1>]
         [1.00 color rgb <1, 0.15, 0.1>]
      }
   }
   #switch (Fig02_Variant)
      #case (0) QMap_Sci_Vis(0.3, 0.035) #break
      #case (1) finish { ambient 1 diffuse 0 } #break
      #case (2) finish { ambient 0.1 diffuse 0.8 } #break
   #end
   rotate <0, -15, 0>
}

// a colour key: the field's colour_map as a bar, also sci-vis (so flat)
box { <-1.6, -1.75, 0>, <1.6, -1.6, 0.05>
   pigment { gradient x color_map {
         [0.00 color rgb <0.15, 0.2, 0.95>] [0.30 color rgb <0.1, 0.8, 0.95>]
         [0.50 color rgb <0.2, 0.9, 0.3>]   [0.70 color rgb <1, 0.9, 0.1>]
         [1.00 color rgb <1, 0.15, 0.1>] } scale 3.2 translate <-1.6, 0, 0> }
   finish { ambient 1 diffuse 0 }
}
