// Fig. 10 of Hall 1999: "An illustration of the effects of different binary textures and
// the way they adapt to light intensity."
//  * the ball: cross-hatching that adapts by changing the grid gap only (gap_bands);
//    ball and wall have ordinary textures underneath, and since the intensity I is that of
//    the reflected light, adaptation runs continuously across the different colours.
//    The ball is coloured as section 3.4 describes: points in the texture get the
//    reflected light L (operators B_ALONE, A_ALONE), points out of it the diffuse colour D
//    of the surface (operators A_ALONE, B_ALONE); the wall and floor are ink on paper;
//  * the figure (the mesh2 vase standing in for Venus): only the slab width adapts
//    (width_bands), which gives subtle shading;
//  * the snowman: the mark expression changes with intensity: in the darkest region every
//    point is in; in the next, out points are black and in points white; in the next the
//    roles are reversed; the brightest region is always out. The hat is darker than the
//    body, so it supports only three of these regions.
//
// Render: povray-qmap +Ifig10_binary_textures.pov +W720 +H480
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig10_binary_textures.pov +Ofig10_binary_textures.png +W720 +H480
//
// For the picture test (tests/render/figures_test.cpp), Declare=Fig10_Ball=N renders the
// ball's Q-map with other colours but the same texture G: 1 photoreal (L everywhere),
// 2 flat diffuse colour (D everywhere), 3 the in/out mask (in black, out white).
// Declare=Fig10_Variant=N renders the whole scene for the adaptation tests: 1 every Q-map
// passing the lit colour L (the photoreal picture: its largest channel is the intensity I
// the marks adapt to), 2 the objects as flat ids (ball red, figure green, snowman blue, the
// rest white); 0, the default, is the figure.
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 }

camera { location <0, 2.2, -7.5> look_at <0, 1.1, 0> angle 50
         right x * image_width / image_height }
light_source { <-6, 8, -6> color rgb 1 }
light_source { <5, 3, -7> color rgb 0.15 shadowless }
background { color rgb 1 }

#declare Ink = rgb 0;
#declare Paper = rgb 1;
#ifndef (Fig10_Variant) #declare Fig10_Variant = 0; #end
#if (Fig10_Variant < 0 | Fig10_Variant > 2)
   #error concat("Fig10_Variant must be 0 (the figure), 1 or 2, not ", str(Fig10_Variant, 0, 3), "\n")
#end
// the last items of every Q-map: in variant 1 both cases show L (X' = L, Y' = X')
#macro Fig10_Light_Only()
   #if (Fig10_Variant = 1)
      in  { operators QM_B_ALONE, QM_A_ALONE }
      out { operators QM_B_ALONE, QM_A_ALONE }
   #end
#end
// an object's texture: in variant 2 a flat id colour instead
#macro Fig10_Texture(Id, Texture)
   #if (Fig10_Variant = 2) texture { pigment { color Id } finish { ambient 1 diffuse 0 } }
   #else texture { Texture }
   #end
#end

// ball and wall: gap adaptation only
#declare Gap_Only =
   qmap {
      scale 0.05
      translate <0.011, 0.013, 0.017>   // keep slab planes off the flat faces
      gap 1  gap_base 1.8  gap_bands 5
      width 0.3
      marks { QM_MARK_CROSS_HATCH }
      in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
      out { color Paper  operators QM_A_ALONE, QM_A_ALONE }
      Fig10_Light_Only()
   }
// the ball: the same texture G; in = reflected light L, out = diffuse colour D
#ifndef (Fig10_Ball) #declare Fig10_Ball = 0; #end
#declare Ball_Q =
   qmap {
      Gap_Only
      #switch (Fig10_Ball)
      #case (0)  // the figure
         in  { operators QM_B_ALONE, QM_A_ALONE }   // X' = L, Y' = X' = L
         out { operators QM_A_ALONE, QM_B_ALONE }   // X' = Z, Y' = Y  = D
      #break
      #case (1)  // photoreal: L everywhere
         in  { operators QM_B_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      #break
      #case (2)  // flat: D everywhere
         in  { operators QM_A_ALONE, QM_B_ALONE }
         out { operators QM_A_ALONE, QM_B_ALONE }
      #break
      #case (3)  // the mask: in black, out white
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color Paper  operators QM_A_ALONE, QM_A_ALONE }
      #break
      #else
         #error concat("Fig10_Ball must be 0 (the figure), 1, 2 or 3, not ", str(Fig10_Ball, 0, 3), "\n")
      #end
      Fig10_Light_Only()
   }
object { QMap_Obj_Ball scale 2.4 translate <-2.5, 0, -0.5>
   Fig10_Texture(rgb <1, 0, 0>, texture {
      pigment { checker color rgb <0.9, 0.2, 0.15> color rgb <1, 0.9, 0.3> scale 0.3 }
      finish { ambient 0.1 diffuse 0.8 qmap { Ball_Q } } }) }
object { QMap_Obj_Wall translate <0, 0, 2>
   Fig10_Texture(rgb 1, texture {
      pigment { brick color rgb 0.35 color rgb <0.85, 0.6, 0.45> brick_size <0.5, 0.25, 0.5> mortar 0.03 }
      finish { ambient 0.1 diffuse 0.8 qmap { Gap_Only } } }) }
plane { y, 0 Fig10_Texture(rgb 1, texture { pigment { color rgb 0.8 } finish { ambient 0.1 diffuse 0.8 qmap { Gap_Only } } }) }

// the figure: width adaptation only
#declare wm_vase1_auv = Fig10_Texture(rgb <0, 1, 0>,
   texture {
      pigment { color rgb 0.9 }
      finish {
         ambient 0.1 diffuse 0.8
         qmap {
            scale 0.05
            slab_set { normal <0.2, 1, 0> }
            slab_set { normal <1, 0, 0.3> }
            gap 1
            width 0.9  width_base 1.6  width_bands 6
            marks { "0111" }
            in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
            out { color Paper  operators QM_A_ALONE, QM_A_ALONE }
            Fig10_Light_Only()
         }
      }
   })
// vase1.inc: POV-Ray's sample mesh; found through the library path, else where Debian's
// povray-examples installs it (readable under the default povray.conf)
#if (file_exists("vase1.inc"))
   #include "vase1.inc"
#else
   #include "/usr/share/doc/povray/examples/camera/mesh_camera/vase1.inc"
#end
object { vase1 scale 0.85 translate <0, 0.82, 0> }

// the snowman: mark expressions by intensity (darkest first)
#declare Snow_Q =
   qmap {
      scale 0.06
      gap 1  width 0.3
      marks { "11111111", "01111111", "01111111", "00000000" }
      in  { color_map { [0 color Ink] [0.25 color Ink] [0.25 color Paper] [0.5 color Paper]
                        [0.5 color Ink] [1 color Ink] }
            operators QM_A_ALONE, QM_A_ALONE }
      out { color_map { [0 color Ink] [0.5 color Ink] [0.5 color Paper] [1 color Paper] }
            operators QM_A_ALONE, QM_A_ALONE }
      Fig10_Light_Only()
   }
#declare Snow_Body = Fig10_Texture(rgb <0, 0, 1>, texture { pigment { color rgb 1 } finish { ambient 0.1 diffuse 0.8 qmap { Snow_Q } } })
#declare Snow_Hat = Fig10_Texture(rgb <0, 0, 1>, texture { pigment { color rgb 0.4 } finish { ambient 0.1 diffuse 0.8 qmap { Snow_Q } } })
object { QMap_Snowman(Snow_Body, Snow_Hat)
   scale 1.1 rotate <0, -25, 0> translate <2.4, 0, -0.3> }
