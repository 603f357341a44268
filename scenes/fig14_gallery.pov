// Fig. 14 of Hall 1999: "A compendium of images made by Q-mapping, showing the variety of
// styles the method is capable of." A row of bottles and figures, each in another style of
// qmap_styles.inc: the small black-and-white pen-and-ink bottle (QMap_Pen_And_Ink in black on
// white: QMap_F_Pen_And_Ink is sepia on cream), the coloured ink-wash
// bottle, the large pastel bottle, the marble figure (white and photoreal marks whose
// figure/ground relation reverses between dark and light), the wooden table, the fur hat,
// the bottle with the reversed (pale) shadow, the falling bottle with tinged shadow, and
// the cut-away figure. Figures are the mesh2 vase of POV-Ray's samples. The ground is a
// quiet paper wall, so that the styles read against it; the marble's veins are thin, far
// apart and pale (a vein colour close to the stone's); the pen-and-ink bottle stands at the
// front left, clear of the cut-away vase behind it.
//
// For the picture test (tests/render/figures_test.cpp): Declare=Fig14_Mask=1 draws the
// pen-and-ink bottle flat red (ambient 1, no Q-map), everything else as it is;
// Declare=Fig14_Mask=2 the flat red bottle alone. The bottle is in view where the red
// pixels of the first are nearly all those of the second. Declare=Fig14_Mask=3 draws every
// object flat (ambient 1): the pen-and-ink bottle red, the cut-away vase green, the toon ball
// blue, the rest white on a black background (object ids); Declare=Fig14_Mask=4 makes the
// cut-away vase solid (its finish without the Q-map), so that its kept bars are where the two
// agree and its holes where they differ. In the ids the reversed-shadow bottle is yellow,
// the tinted-shadow bottle magenta, the ink-wash bottle orange <1, 0.5, 0>, the pastel bottle
// violet <0.5, 0, 1>, the marble vase azure <0, 0.5, 1>, the table lime <0.5, 1, 0>, the fur hat
// rose <1, 0, 0.5>, the half-tone ball cyan; Declare=Fig14_Mask=5 shows those eight objects' lit
// colour L (their finishes' light with QMap_Photoreal: I is its largest channel).
//
// Render: povray-qmap +Ifig14_gallery.pov +W800 +H450
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig14_gallery.pov +Ofig14_gallery.png +W800 +H450
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3.2, -11> look_at <0, 1.1, 0> angle 52
         right x * image_width / image_height }
light_source { <-8, 12, -9> color rgb 1 }
light_source { <7, 4, -9> color rgb 0.25 shadowless }
#ifndef (Fig14_Mask) #declare Fig14_Mask = 0; #end
background { color #if (Fig14_Mask = 3) rgb 0 #else rgb <0.93, 0.91, 0.86> #end }

#declare Green_Glass = pigment { color rgb <0.25, 0.6, 0.3> };
// Fig14_Mask=3: an object's flat id colour in place of its texture (a macro call's textures
// below are written only when it is not 3)
#macro Gallery_Id(Id) texture { pigment { color Id } finish { ambient 1 diffuse 0 } } #end
#declare Ids = (Fig14_Mask = 3);
// Fig14_Mask=5: a panel's lit colour L (QMap_Photoreal) in place of its style
#declare Gallery_Lit = finish { ambient 0.1 diffuse 0.8 qmap { QMap_Photoreal } }

// the small black-and-white pen-and-ink bottle, front left
object { QMap_Obj_Bottle scale 0.8 translate <-2.6, 0, -0.9>
   #if (Fig14_Mask = 1 | Fig14_Mask = 2 | Ids)
      pigment { color rgb <1, 0, 0> } finish { ambient 1 diffuse 0 }
   #else
      pigment { Green_Glass } QMap_Pen_And_Ink(rgb 0, rgb 1, 0.05)   // black on white
   #end
}

#if (Fig14_Mask != 2)

// the wooden table (wood)
object { QMap_Obj_Table scale <1.25, 1, 1.1>
   pigment { color rgb <0.7, 0.45, 0.25> } finish { #if (Fig14_Mask = 5) Gallery_Lit #else QMap_F_Wood #end } #if (Ids) Gallery_Id(rgb <0.5, 1, 0>) #end }

// back row: ink wash, pastel (large), reversed shadow
object { QMap_Obj_Bottle scale 0.8 translate <-1.9, 0, 0.9> pigment { color rgb <0.2, 0.35, 0.8> } finish { #if (Fig14_Mask = 5) Gallery_Lit #else QMap_F_Ink_Wash #end } #if (Ids) Gallery_Id(rgb <1, 0.5, 0>) #end }
object { QMap_Obj_Bottle scale 1.25 translate <-0.4, 0, 1.0> pigment { color rgb <0.9, 0.5, 0.35> } finish { #if (Fig14_Mask = 5) Gallery_Lit #else QMap_F_Pastel #end } #if (Ids) Gallery_Id(rgb <0.5, 0, 1>) #end }
object { QMap_Obj_Bottle scale 0.8 translate <3.4, 0, 0.9> pigment { Green_Glass }
   #if (Fig14_Mask = 5) finish { ambient 0.1 diffuse 0.8 qmap { QMap_Photoreal } }
   #else finish { QMap_F_Reversed_Shadow } #end
   #if (Ids) Gallery_Id(rgb <1, 1, 0>) #end }

// the falling bottle with a tinged shadow
object { QMap_Obj_Bottle scale 0.8 rotate <0, 0, -65> translate <1.2, 0.42, -0.9>
   pigment { color rgb <0.85, 0.8, 0.3> }
   #if (Fig14_Mask = 5) finish { QMap_F_Photoreal } #else finish { QMap_F_Tinted_Shadow } #end
   #if (Ids) Gallery_Id(rgb <1, 0, 1>) #end }

// figures: marble and cut-away (vase1.inc reads its texture from wm_vase1_auv)
// the marble: QMap_Marble's white and photoreal marks (their figure and ground swap between
// dark and light), with thinner (width 0.12), lower-frequency (scale 0.5) and paler veins (a vein colour
// close to the lit stone's)
#declare Gallery_Marble = finish {
   ambient 0.12 diffuse 0.75 specular 0.4 roughness 0.01
   qmap {
      scale 0.5
      squiggle { amplitude 1.2 wavelength 4
                 amplitude_noise  { range <0.3, 1.5> samples 6 period 10 seed 31 }
                 wavelength_noise { range <0.6, 1.6> samples 6 period 10 seed 32 } }
      gap 1  width 0.12
      marks { "10010110", "01101001" }
      in  { color rgb <0.88, 0.86, 0.84>  operators QM_A_ALONE, QM_A_ALONE }
      out { operators QM_B_ALONE, QM_A_ALONE }
   }
}
#declare wm_vase1_auv = #if (Ids) Gallery_Id(rgb <0, 0.5, 1>) #else texture { pigment { color rgb <0.85, 0.83, 0.8> } finish { #if (Fig14_Mask = 5) Gallery_Lit #else Gallery_Marble #end } } #end
#if (file_exists("vase1.inc"))                 // POV-Ray's sample mesh: the library path,
   #include "vase1.inc"
#else                                          // else where Debian's povray-examples has it
   #include "/usr/share/doc/povray/examples/camera/mesh_camera/vase1.inc"
#end
object { vase1 scale 0.6 translate <1.4, 0.58, 0.9> }
#undef vase1
#declare wm_vase1_auv =
   #if (Ids) Gallery_Id(rgb <0, 1, 0>)
   #elseif (Fig14_Mask = 4)   // solid: QMap_Cut_Away's finish without its Q-map
      texture { pigment { color rgb <0.9, 0.6, 0.4> } finish { ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02 } }
   #else texture { pigment { color rgb <0.9, 0.6, 0.4> } QMap_Cut_Away(0.35, 0.25) }
   #end
#if (file_exists("vase1.inc"))                 // POV-Ray's sample mesh: the library path,
   #include "vase1.inc"
#else                                          // else where Debian's povray-examples has it
   #include "/usr/share/doc/povray/examples/camera/mesh_camera/vase1.inc"
#end
object { vase1 scale 0.6 translate <-3.0, 0.58, 0.9> }   // back left: the pen bottle is in front

// the fur hat, on a stand
union {
   sphere { 0, 1 scale <0.6, 0.42, 0.6> translate <0, 0.75, 0>
            #if (Ids) Gallery_Id(rgb <1, 0, 0.5>) #else pigment { color rgb 1 } finish { #if (Fig14_Mask = 5) Gallery_Lit #else QMap_F_Fur #end } #end }
   cylinder { 0, <0, 0.6, 0>, 0.08 #if (Ids) Gallery_Id(rgb 1) #else pigment { color rgb 0.3 } finish { QMap_F_Photoreal } #end }
   translate <-0.3, 0, -0.9>
}

// a toon ball and a half-tone ball in front
sphere { <2.9, 0.35, -0.9>, 0.35 pigment { color rgb <0.95, 0.3, 0.2> } finish { QMap_F_Toon } #if (Ids) Gallery_Id(rgb <0, 0, 1>) #end }
sphere { <0.2, 0.3, -1.3>, 0.3 pigment { color rgb 0.8 } finish { #if (Fig14_Mask = 5) Gallery_Lit #else QMap_F_Half_Tone #end } #if (Ids) Gallery_Id(rgb <0, 1, 1>) #end }

// the wall behind: quiet paper
box { <-8, -3, 2.5>, <8, 8, 2.7> pigment { color rgb <0.93, 0.91, 0.86> } finish { ambient 0.55 diffuse 0.35 } #if (Ids) Gallery_Id(rgb 1) #end }
#end
