// Fig. 8 of Hall 1999: "Slab sets, their definition (left), adaptation (middle), and
// adjustment (right)."
//  1. Definition: one slab set (normal y, origin 0): slabs of width w0 = 0.3 centred on the
//     planes d = k g0, g0 = 1 (docs/qmap-reference.md 5.5): on the plate, horizontal lines
//     covering w0 / g0 of it.
//  2. Adaptation (Eq. 8): the plate's light runs from dark (left) to bright (right) in four
//     bands of I; with gap_base 2 the gap doubles from band to band, and since the base is
//     a whole number every line of a bright band continues into the darker band unbroken.
//  3. Non-integer base (the caption's "non-integer 'b' breaks lines"): the same plate with
//     gap_base 1.5: the gap grows by half from band to band, so the planes of a band are
//     not all planes of the darker band beside it, and lines end at the band boundary
//     (every second line of band 1 has no continuation in band 0, and so on).
//  4. Adjustment (Eq. 10): two spheres under the same slab set (normal y). Top: width_adjust
//     on, w <- w |n x m|: the slabs keep an even width on the surface, so the lines stay
//     thin toward the poles. Bottom: width_adjust off: where the planes meet the surface at
//     a grazing angle (toward the poles) the slabs spread into wide bands.
//
// Layout (used by the picture test tests/render/figures_test.cpp): orthographic camera
// 12 x 3 units; panel 1 is the square of half-size 1.2 centred at <-4.5, 0.1>, panel 2 the
// same at <-1.5, 0.1>, panel 3 at <1.5, 0.1>; the spheres (radius 0.6) are centred at
// <4.5, 0.75> (adjusted) and <4.5, -0.65> (not adjusted). Marks are 0.1 units apart on the plates (scale 0.1), 0.2 on
// the spheres (scale 0.2, width 0.45, normal <0, 1, -1>: a plane touches each sphere at the
// set's pole, toward the camera, where the unadjusted slab widens into a cap), whose paper is
// rgb 0.92.
//
// Render: povray-qmap +Ifig08_slab_sets.pov +W1200 +H300
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig08_slab_sets.pov +Ofig08_slab_sets.png +W1200 +H300
#version 3.7;
#include "qmap.inc"

global_settings { assumed_gamma 1.0 }

camera { orthographic location <0, 0, -10> look_at 0 right 12 * x up 3 * y }
light_source { <0, 0, -100> color rgb 1 }
background { color rgb 1 }

#macro Ink_Paper()
   in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
   out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
#end

// 1. definition
box { <-1.2, -1.2, 0>, <1.2, 1.2, 0.1>
   pigment { color rgb 1 }
   finish { ambient 1 diffuse 0
            qmap { scale 0.1 slab_set { normal y } gap 1 width 0.3 marks { "01" } Ink_Paper() } }
   translate <-4.5, 0.1, 0> }

// 2. adaptation: I = the pigment (ambient 1), rising left to right across four bands
box { <-1.2, -1.2, 0>, <1.2, 1.2, 0.1>
   pigment { gradient x color_map { [0 color rgb 0] [1 color rgb 1] } scale 2.4 translate -1.2 * x }
   finish { ambient 1 diffuse 0
            qmap { scale 0.1 slab_set { normal y } gap 1 gap_base 2 gap_bands 4 width 0.3
                   marks { "01" } Ink_Paper() } }
   translate <-1.5, 0.1, 0> }

// 3. non-integer base: the same plate, gap_base 1.5 (Fig08_Base: the picture test's mutation
//    check sets it to a whole number)
#ifndef (Fig08_Base) #declare Fig08_Base = 1.5; #end
box { <-1.2, -1.2, 0>, <1.2, 1.2, 0.1>
   pigment { gradient x color_map { [0 color rgb 0] [1 color rgb 1] } scale 2.4 translate -1.2 * x }
   finish { ambient 1 diffuse 0
            qmap { scale 0.1 slab_set { normal y } gap 1 gap_base Fig08_Base gap_bands 4 width 0.3
                   marks { "01" } Ink_Paper() } }
   translate <1.5, 0.1, 0> }

// 4. adjustment: the same slab set on two spheres, adjusted (top) and not (bottom)
#macro Sphere_Q(Adjust)
   qmap { scale 0.2 slab_set { normal <0, 1, -1> } gap 1 width 0.45 width_adjust Adjust
          marks { "01" }
          in  { color rgb 0     operators QM_A_ALONE, QM_A_ALONE }
          out { color rgb 0.92  operators QM_A_ALONE, QM_A_ALONE } }  // pale paper: the silhouette shows
#end
sphere { 0, 0.6 pigment { color rgb 1 } finish { ambient 0.2 diffuse 0.8 Sphere_Q(on) }
         translate <4.5, 0.75, 0> }
sphere { 0, 0.6 pigment { color rgb 1 } finish { ambient 0.2 diffuse 0.8 Sphere_Q(off) }
         translate <4.5, -0.65, 0> }

// frames and labels
#declare Labels = array[4] { "definition", "adaptation (b = 2)", "non-integer b = 1.5: lines break",
                             "adjustment (on / off)" }
#for (I, 0, 3)
   #if (I < 3)
      box { <-1.23, -1.23, 0.05>, <1.23, 1.23, 0.2> translate <-4.5 + 3 * I, 0.1, 0>
            pigment { color rgb 0.6 } finish { ambient 1 diffuse 0 } }
   #end
   text { ttf "cyrvetic.ttf" Labels[I] 0.02, 0 scale 0.14 translate <-5.7 + 3 * I, -1.38, 0>
          pigment { color rgb 0 } finish { ambient 1 diffuse 0 } }
#end
