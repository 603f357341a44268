// Fig. 14 of Hall 1999, the face in a red hat: a polygonal head whose "shallow" inner
// edges are filtered out. The head (CGAL's head.off, CC0) is a mesh2 with flat facets;
// its feature lines (docs/qmap-reference.md section 14) draw an inner line only where
// two facets meet at more than the crease angle, so the eyes, nose, lips and ears are
// drawn and the gently curving cheeks and forehead are not. The hat is CSG, drawn in red
// ink with the same kind of lines.
//
// The build writes head.inc to build/scenes/meshes (scenes/CMakeLists.txt), a folder on
// povray-qmap's library path (an installed povray-qmap has it beside qmap.inc), so from any
// folder:
//   povray-qmap +Ifig14_face_mesh.pov +W400 +H400
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_face_mesh.pov +Ofig14_face_mesh.png +W400 +H400
//
// Declare=Face_Crease=DEGREES sets the crease angle [28]; Declare=Face_Test=1 draws the
// lines alone, black on a white head with no hat (tests/render/figures_test.cpp).
#version 3.7;
#include "qmap_styles.inc"
#if (!file_exists("head.inc"))
   #error "fig14_face_mesh.pov: no head.inc on the library path; the build makes it (cmake --build <build>), or add +L<its folder>\n"
#end
#include "head.inc"

#ifndef (Face_Crease) #declare Face_Crease = 28; #end
#ifndef (Face_Test) #declare Face_Test = 0; #end

global_settings { assumed_gamma 1.0 }
camera { location <-30, 13, -16> look_at <0, 11.5, 0> angle 44 }
light_source { <-30, 30, -10> color rgb 1 }
light_source { <20, 10, -30> color rgb 0.3 shadowless }
background { color rgb 1 }

#declare Face_Lines = finish {
   lines {
      profile { width 0.005 }
      inner   { width 0.0025 angle Face_Crease }
      boundary { width 0.0025 }
   }
}

object { Head_Mesh
   #if (Face_Test)
      pigment { color rgb 1 } finish { Face_Lines ambient 1 diffuse 0 }
   #else
      pigment { color rgb <0.9, 0.8, 0.72> }
      finish { Face_Lines ambient 0.15 diffuse 0.8
               qmap { QMap_Cross_Hatch_Block(0.1, rgb 0.15) scale 0.45 rotate <20, 40, 0> } }
   #end
}

#if (!Face_Test)
   // The red hat: a crown and a brim, drawn in red ink on white with light-adaptive hatching.
   union {
      cylinder { <0, 15.6, 0.3>, <0, 20.5, 0.3>, 5.6 }
      cylinder { <0, 15.4, 0.3>, <0, 15.8, 0.3>, 8.8 }
      pigment { color rgb <0.85, 0.1, 0.08> }
      finish { Face_Lines ambient 0.1 diffuse 0.85
               qmap { QMap_Cross_Hatch_Block(0.2, rgb <0.75, 0.05, 0.05>) scale 0.5 rotate <0, 30, 60> } }
   }
#end
