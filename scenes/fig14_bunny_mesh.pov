// Fig. 14 (gallery), mesh case: the Stanford bunny (CGAL's bunny00.off, CC0),
// converted by qmap-mesh to a mesh2 with its profile edges, drawn in pen and
// ink. Q-mapping does not care how the object is represented: the same
// QMap_F_Cross_Hatch finish draws CSG, isosurfaces and this mesh alike.
//
// The build writes bunny.inc to build/scenes/meshes (scenes/CMakeLists.txt), a folder on
// povray-qmap's library path (an installed povray-qmap has it beside qmap.inc), so from any
// folder:
//   povray-qmap +Ifig14_bunny_mesh.pov +W640 +H480
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_bunny_mesh.pov +Ofig14_bunny_mesh.png +W640 +H480
// The edges were extracted for this camera (qmap-mesh --eye = the camera location).
#version 3.7;
#include "qmap_styles.inc"
#if (!file_exists("bunny.inc"))
   #error "fig14_bunny_mesh.pov: no bunny.inc on the library path; the build makes it (cmake --build <build>), or add +L<its folder>\n"
#end
#include "bunny.inc"

global_settings { assumed_gamma 1.0 }

camera { location <-1.5, 0.6, -1.7> look_at <0, -0.02, 0> angle 34 }
light_source { <-3, 4, -3> color rgb 1 }
light_source { <3, 1, -4> color rgb 0.3 shadowless }
background { color rgb 1 }

// Texture transforms scale the Q-map with it: marks a quarter of the style's size.
object { Bunny
  texture { pigment { color rgb <0.85, 0.8, 0.7> } finish { QMap_F_Cross_Hatch } scale 0.25 }
}
object { Bunny_Profile_Edges
  pigment { color rgb 0.05 } finish { ambient 1 diffuse 0 }
}
plane { y, -0.494
  texture { pigment { color rgb 1 } finish { QMap_F_Parallel_Hatch } scale 0.25 }
}
