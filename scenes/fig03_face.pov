// Fig. 3 of Hall 1999, the face: a cartoon head that turns while its "stubble" stays on the
// skin, under hair whose squiggle straightens with the light.
//  * The stubble is a Q-map on the chin, jaw and upper lip: one slab set broken by a fracture
//    into short dark strokes, written inside the head's texture, so that it is fixed to the
//    head (docs/qmap-reference.md section 9) and turns with it. It does not adapt to the
//    light (stubble is there in the light too): frame to frame the strokes are the same
//    strokes on the same skin.
//  * The hair is a cap of ginger hair drawn in brown lines whose squiggle amplitude adapts to
//    the intensity with base and bands (amplitude 0.6 of a gap, amplitude_base 0.1,
//    amplitude_bands 3: 0.6 in the darkest third of I, 0.06 in the middle one, 0.006 in the
//    lightest): wavy where the hair is in shadow, straight where it catches the light. And
//    it straightens with time, as the paper's text has it: the amplitude is scaled by
//    1 - 0.85 clock (full at clock 0, 0.15 of it at clock 1).
// The head turns about its vertical axis with the clock (-35 degrees at clock 0, +35 at 1);
// camera, lights, neck and shoulders stay put.
//
// Render the still (clock 0.5, the head facing the camera):
//   povray-qmap +Ifig03_face.pov +W480 +H360
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/fig03_face.pov +Ofig03_face.png +W480 +H360
// Render the turning head (24 frames; the .ini names the scene relative to the working
// directory, so run it from scenes/, or from anywhere with +IDIR/fig03_face.pov):
//   povray-qmap fig03_face.ini
//
// Declare= switches for tests/render/figures_test.cpp. Face_Test changes colours only, never
// the texture G of a Q-map:
//   Face_Test=1   mask: stubble in black, out yellow <1,1,0>; hair in blue, out red (lit
//                 as in the figure, so that the marks adapt alike); the rest of the figure
//                 flat white, the background green
//   Face_Test=2   the head's object coordinates as its colour, no Q-maps: r, g, b =
//                 (x + 1.1) / 2.2, (y + 1.4) / 2.8, (z + 1.1) / 2.2; all else black
//   Face_Test=3   photoreal: both Q-maps pass the light L through, so that I can be read
//   Face_Chin=1   the camera looks at the chin and cheeks from closer up (angle 10)
// These two change G:
//   Face_Hair_Straight=1   the hair's squiggle amplitude is 0 (straight lines)
//   Face_Stubble_World=1   the stubble's Q-map undoes the head's turn, so that its strokes
//                          stay in world space (the coherence test's negative control)
#version 3.7;
#include "qmap.inc"

#ifndef (Face_Test) #declare Face_Test = 0; #end
#ifndef (Face_Hair_Straight) #declare Face_Hair_Straight = 0; #end
#ifndef (Face_Stubble_World) #declare Face_Stubble_World = 0; #end
#ifndef (Face_Chin) #declare Face_Chin = 0; #end
#if (Face_Test != 0 & Face_Test != 1 & Face_Test != 2 & Face_Test != 3)
   #error concat("fig03_face.pov: Face_Test is ", str(Face_Test, 0, 3), "; allowed: 0, 1, 2, 3\n")
#end

global_settings { assumed_gamma 1.0 }

#declare Turn = -35 + 70 * clock;                  // degrees about y
#declare Head_Turn = transform { rotate y * Turn translate <0, 0.35, 0> }

#if (Face_Chin)   // the tests' close-up of the chin and cheeks
   camera { location <0, 0, -7.5> look_at <0, -0.5, 0> angle 10
            right x * image_width / image_height }
#else
   camera { location <0, 0, -7.5> look_at <0, 0, 0> angle 32
            right x * image_width / image_height }
#end
light_source { <-8, 5, -4> color rgb 1 }
light_source { <5, -1, -7> color rgb 0.15 shadowless }
background { color #switch (Face_Test) #case (1) rgb <0, 1, 0> #break
                                       #case (2) rgb 0 #break
                                       #else rgb <0.93, 0.95, 1> #end }

// Face_Test=2: the object coordinates of the head as its colour (average of three maps,
// each 3 times its share)
#declare Coordinates = texture {
   pigment { average pigment_map {
      [1 function { (x + 1.1) / 2.2 } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
      [1 function { (y + 1.4) / 2.8 } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
      [1 function { (z + 1.1) / 2.2 } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
   } }
   finish { ambient 1 diffuse 0 }
}

// ---- colours by variant -------------------------------------------------------------------
// A flat colour (mask and coordinate variants: white / black) or the figure's pigment.
#macro Face_Flat(Figure_Colour)
   #switch (Face_Test)
      #case (1) pigment { color rgb 1 } finish { ambient 1 diffuse 0 } #break
      #case (2) Coordinates #break
      #else pigment { color Figure_Colour }
            finish { ambient 0.2 diffuse 0.75 specular 0.2 roughness 0.05
                     #if (Face_Test = 0) lines { profile { width 0.006 } } #end }
   #end
#end
// The in/out colours of a Q-map: the figure's ink over the light, or the mask's pair.
#macro Face_In_Out(Ink, Mask_In, Mask_Out)
   #switch (Face_Test)
      #case (1)
         in  { color Mask_In  operators QM_A_ALONE, QM_A_ALONE }
         out { color Mask_Out operators QM_A_ALONE, QM_A_ALONE }
      #break
      #case (3)
         in  { operators QM_B_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      #break
      #else
         in  { color Ink operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
   #end
#end
// The finish of a Q-mapped texture: the same light in every variant (I, and so the marks,
// do not change), the profile line in the figure only.
#macro Face_Finish(Ambient, Diffuse, Q)
   finish {
      ambient Ambient diffuse Diffuse specular 0.2 roughness 0.05
      #if (Face_Test = 0) lines { profile { width 0.006 } } #end
      qmap { Q }
   }
#end

// ---- the stubble and the hair ---------------------------------------------------------------
// Stubble: slabs of normal x, 0.35 of a gap wide, cut by the fracture into boxes of one gap
// (0.035 units) and turned by up to 35 degrees: short strokes in every direction.
#declare Stubble = qmap {
   scale 0.035
   slab_set { normal x gap 1 width 0.35 }
   fracture { angle 35 period 8 samples 8 seed 3 }
   #if (Face_Stubble_World) transform { Head_Turn inverse } #end
   Face_In_Out(rgb <0.2, 0.15, 0.15>, rgb 0, rgb <1, 1, 0>)
}
// Hair: lines of normal x, their squiggle amplitude adapting to I (the darkest third wavy) and
// falling with the clock.
#declare Hair = qmap {
   scale 0.07
   slab_set { normal x gap 1 width 0.3 }
   squiggle { amplitude (Face_Hair_Straight ? 0 : 0.6 * (1 - 0.85 * clock)) amplitude_base 0.1 amplitude_bands 3
              wavelength 2 }
   Face_In_Out(rgb <0.3, 0.12, 0.03>, rgb <0, 0, 1>, rgb <1, 0, 0>)
}

#declare Skin_Colour = rgb <0.98, 0.76, 0.6>;
#declare Skin = texture {
   pigment { color #if (Face_Test = 1) rgb 1 #else Skin_Colour #end }
   finish {
      #if (Face_Test = 1) ambient 1 diffuse 0
      #else ambient 0.2 diffuse 0.75 specular 0.2 roughness 0.05
            #if (Face_Test = 0) lines { profile { width 0.006 } } #end
      #end
   }
}
#declare Stubbled_Skin = texture {
   pigment { color Skin_Colour }
   Face_Finish(0.2, 0.75, Stubble)
}
// The stubble grows below the nose (y < -0.28) on the front of the head (z < 0.3).
#declare Head_Skin = texture {
   #if (Face_Test = 2) Coordinates #else
   function { select(y + 0.28, select(z - 0.3, 0.75, 0.25), 0.25) }
   texture_map { [0.5 Skin] [0.5 Stubbled_Skin] }
   #end
}
#declare Hair_Texture = texture {
   #if (Face_Test = 2) Coordinates #else
   pigment { color rgb <0.9, 0.5, 0.18> }
   Face_Finish(0.06, 0.85, Hair)
   #end
}
// ---- the head (object coordinates: centre 0, facing -z) -------------------------------------
#declare Head_Shape = sphere { 0, 1 scale <0.82, 1, 0.88> }
#declare Hair_Cap = intersection {
   sphere { 0, 1 scale <0.82, 1, 0.88> * 1.06 }
   plane { <0, -1, -0.42>, -0.18 / vlength(<0, 1, 0.42>) }   // y + 0.42 z > 0.18
}
union {
   object { Head_Shape texture { Head_Skin } }
   object { Hair_Cap texture { Hair_Texture } }
   union {                                                   // ears and nose
      sphere { 0, 1 scale <0.09, 0.21, 0.14> translate <-0.8, -0.02, 0.05> }
      sphere { 0, 1 scale <0.09, 0.21, 0.14> translate <0.8, -0.02, 0.05> }
      sphere { 0, 1 scale <0.14, 0.19, 0.17> translate <0, -0.1, -0.86> }
      texture { Face_Flat(Skin_Colour) }
   }
   union {                                                   // eyes
      sphere { <-0.27, 0.2, -0.72>, 0.13 }
      sphere { <0.27, 0.2, -0.72>, 0.13 }
      texture { Face_Flat(rgb 1) }
   }
   union {
      sphere { <-0.27, 0.2, -0.84>, 0.055 }
      sphere { <0.27, 0.2, -0.84>, 0.055 }
      texture { Face_Flat(rgb 0.05) }
   }
   union {                                                   // brows
      cylinder { <-0.4, 0.41, -0.7>, <-0.15, 0.44, -0.78>, 0.035 }
      cylinder { <0.4, 0.41, -0.7>, <0.15, 0.44, -0.78>, 0.035 }
      texture { Face_Flat(rgb <0.45, 0.2, 0.06>) }
   }
   intersection {                                            // the smile
      torus { 0.2, 0.035 rotate x * 90 }
      plane { y, -0.05 }
      translate <0, -0.36, -0.8>
      texture { Face_Flat(rgb <0.6, 0.1, 0.1>) }
   }
   transform { Head_Turn }
}

// the neck and the shoulders, which do not turn
#macro Body(Figure_Colour)
   #if (Face_Test = 2) pigment { color rgb 0 } finish { ambient 1 diffuse 0 }
   #else Face_Flat(Figure_Colour) #end
#end
union {
   cylinder { <0, -1.3, 0.1>, <0, -0.3, 0.1>, 0.33 texture { Body(Skin_Colour) } }
   sphere { 0, 1 scale <1.5, 0.5, 0.75> translate <0, -1.5, 0.15>
            texture { Body(rgb <0.2, 0.45, 0.7>) } }
}
