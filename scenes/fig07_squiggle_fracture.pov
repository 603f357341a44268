// Fig. 7 of Hall 1999: "An illustration of the effects of random transform and
// multi-valued transform." An extreme squiggle (R, Eq. 5-6) on the figure (the mesh2
// vase of POV-Ray's samples stands in for Venus): a scribble of lines 3 to 4 pixels wide with
// gaps of 6 and more at 640x480, denser (cross-hatched) where the figure is dark; a lesser
// squiggle making the wood of the table, with knots and blemishes from the multi-valued
// fracture (N, Eq. 7: patches of grain turned by up to 25 degrees, overlapping or parted at
// their seams); and a fracture on the wall behind the bottle: large blocks of grey with
// white lines, turned apart, with blank white cracks between them.
//
// The picture test (tests/render/figures_test.cpp, Fig07ScribbleAndBlankCracks) measures
// the figure's lines and gaps and the wall's cracks in fixed windows of the 640x480 picture.
//
// Render: povray-qmap +Ifig07_squiggle_fracture.pov +W640 +H480
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig07_squiggle_fracture.pov +Ofig07_squiggle_fracture.png +W640 +H480
#version 3.7;
#include "qmap_styles.inc"
#include "qmap_objects.inc"

global_settings { assumed_gamma 1.0 }

camera { location <0.6, 2.4, -6.4> look_at <0, 1.1, 0> angle 42
         right x * image_width / image_height }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <5, 3, -7> color rgb 0.25 shadowless }
background { color rgb 1 }

// the figure: cross-hatching under an extreme squiggle
#declare wm_vase1_auv =
   texture {
      pigment { color rgb <0.9, 0.85, 0.8> }
      finish {
         ambient 0.1 diffuse 0.8
         qmap {
            scale 0.1                                // 0.08 units: 10 pixels at 640x480
            squiggle { amplitude 2.5 wavelength 6
                       amplitude_noise  { range <0.5, 1.5> samples 6 period 30 seed 2 }
                       wavelength_noise { range <0.6, 1.4> samples 6 period 30 seed 3 } }
            gap 1  gap_base 1.5  gap_bands 4  width 0.3
            marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", "00001111" }
            in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
            out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
         }
      }
   }
#if (file_exists("vase1.inc"))                 // POV-Ray's sample mesh: the library path,
   #include "vase1.inc"
#else                                          // else where Debian's povray-examples has it
   #include "/usr/share/doc/povray/examples/camera/mesh_camera/vase1.inc"
#end
object { vase1 scale 0.8 translate <-1.1, 0.77, -0.2> }

// the table: the wood style (lesser squiggle + fracture blemishes)
// QMap_Wood's grain with a stronger fracture: boxes of 12 grain spacings turned by up to 25
// degrees, whose overlaps and cracks are the knots and blemishes
object { QMap_Obj_Table
   texture { pigment { color rgb <0.7, 0.45, 0.25> }
      finish {
         ambient 0.15 diffuse 0.75 specular 0.2 roughness 0.05
         qmap {
            scale 0.05
            squiggle { amplitude 0.6 wavelength 12
                       amplitude_noise  { range <0.3, 1.7> samples 4 period 30 seed 13 }
                       wavelength_noise { range <0.7, 1.3> samples 4 period 30 seed 14 } }
            fracture { angle 25 period 36 samples 3 seed 15 }
            slab_set { normal <1, 0.15, 0> }
            gap 1
            width 0.3  width_base 1.3  width_bands 3
            marks { QM_MARK1_SET0 }
            in  { color rgbt <0.3, 0.12, 0.03, 0.25>  operators QM_A_OVER_B, QM_A_ALONE }
            out { color rgbt <0.85, 0.55, 0.28, 0.45>  operators QM_A_OVER_B, QM_A_ALONE }
         }
      }
   }
}

// the bottle, pen and ink
object { QMap_Obj_Bottle scale 0.9 translate <1.2, 0, 0.2>
   pigment { color rgb <0.3, 0.6, 0.35> } finish { QMap_F_Pen_And_Ink } }

// the wall: hatching broken by a strong multi-valued transform
object { QMap_Obj_Wall translate <0, -2.2, 1.8>
   pigment { color rgb 0.85 }
   finish {
      ambient 0.1 diffuse 0.8
      // Large blocks (edge 0.5 units: 10 line spacings, about 60 pixels at 640x480) turned
      // by up to 20 degrees. A block is a grey ground with white lines (in = out of the
      // slab), so the cracks, where no block's image lies and the point is "out", are blank
      // white, wider than any line; the white lines widen with the light.
      qmap {
         scale 0.05
         fracture { angle 20 period 30 samples 3 seed 7 }
         slab_set { normal <1, 1, 0> }
         gap 1  width 0.2  width_base 0.75  width_bands 4
         marks { "10" }
         in  { color rgb 0.35  operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1     operators QM_A_ALONE, QM_A_ALONE }
      }
   }
}
