// This work is licensed under the Creative Commons Attribution-ShareAlike 3.0 Unported License.
// To view a copy of this license, visit http://creativecommons.org/licenses/by-sa/3.0/ or send a
// letter to Creative Commons, 444 Castro Street, Suite 900, Mountain View, California, 94041, USA.

//    Persistence of Vision Ray Tracer version 3.7 Include File (povray-qmap)
//    File: qmap.inc
//    Last updated: 2026.12.17
//    Description: constants and macros for the qmap { } finish item of povray-qmap
//                 (P. Hall, "Nonphotorealistic Rendering by Q-mapping", CGF 18(1), 1999).
//
//    Usage: #include "qmap.inc", then use the operator constants in
//    `in { operators O_1, O_2 }` / `out { operators O_1, O_2 }`, the mark constants in
//    `marks { ... }`, the identifier QMap_Photoreal, or the macros QMap_Hatch() and
//    QMap_Blend(), e.g.
//
//        finish { diffuse 0.8 QMap_Hatch(0.2, rgb 0) }
//        finish { diffuse 0.8 qmap { QMap_Photoreal } }
//
//    The operator indices and the mark-expression rule are fixed by the scene-language
//    contract (docs: the qmap block); this file only names them.

#ifndef(QMap_Inc_Temp)
#declare QMap_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
   #debug "including qmap.inc\n"
#end

// --------------------------------------------------------------------------------------------
// Compositing operators (Porter-Duff, Fig. 12). O(A, B): A is the first argument. In a
// compositing block X' = O_1(Z, X) and Y' = O_2(X', Y), with Z the block's colour.
// --------------------------------------------------------------------------------------------
#declare QM_CLEAR     =  0;   // 0
#declare QM_A_ALONE   =  1;   // A
#declare QM_B_ALONE   =  2;   // B
#declare QM_A_OVER_B  =  3;   // A + (1-aA) B
#declare QM_B_OVER_A  =  4;   // B + (1-aB) A
#declare QM_A_IN_B    =  5;   // A aB
#declare QM_B_IN_A    =  6;   // B aA
#declare QM_A_OUT_B   =  7;   // A (1-aB)
#declare QM_B_OUT_A   =  8;   // B (1-aA)
#declare QM_A_ATOP_B  =  9;   // A aB + B (1-aA)
#declare QM_B_ATOP_A  = 10;   // B aA + A (1-aB)
#declare QM_A_XOR_B   = 11;   // A (1-aB) + B (1-aA)
#declare QM_A_PLUS_B  = 12;   // min(A + B, 1) per channel
#declare QM_A_REPL_B  = 13;   // B aA / aB (B with A's opacity; 0 where aB = 0)

// --------------------------------------------------------------------------------------------
// Mark expressions (Eq. 14, Fig. 9). Character r (from 0, left to right) is the in/out status
// for r = In_0 + 2 In_1 + 4 In_2, where In_k is 1 inside a slab of set k. A string has 2^S
// characters for S slab sets: 8 with the three default sets (normals z, x, y), 4 with two.
// --------------------------------------------------------------------------------------------
// Three slab sets (the default)
#declare QM_MARK_HALFTONE    = "00000001";   // in all three sets: half-tone dots
#declare QM_MARK_CROSS_HATCH = "01111111";   // in any set: cross-hatching
#declare QM_MARK_SET0        = "01010101";   // in set 0 (default normal z)
#declare QM_MARK_SET1        = "00110011";   // in set 1 (default normal x)
#declare QM_MARK_SET2        = "00001111";   // in set 2 (default normal y)
#declare QM_MARK_PARITY      = "01101001";   // in an odd number of sets: checker-like weave

// Two slab sets (two slab_set { } blocks), Fig. 9
#declare QM_MARK2_SET0       = "0101";       // in set 0
#declare QM_MARK2_SET1       = "0011";       // in set 1
#declare QM_MARK2_AND        = "0001";       // in both sets: dots at the crossings
#declare QM_MARK2_OR         = "0111";       // in either set: two-way hatching
#declare QM_MARK2_XOR        = "0110";       // in exactly one set: hatching with open crossings

// One slab set
#declare QM_MARK1_SET0       = "01";         // in the set: parallel lines

// --------------------------------------------------------------------------------------------
// Photorealism: in and out both (B_ALONE, A_ALONE), so X' = L and Y' = L. A finish holding
// only this Q-map renders exactly as it does without one. Use it as the start of a stack or
// to switch a style off: qmap { QMap_Photoreal }.
// --------------------------------------------------------------------------------------------
#declare QMap_Photoreal =
   qmap {
      in  { operators QM_B_ALONE, QM_A_ALONE }
      out { operators QM_B_ALONE, QM_A_ALONE }
   }

// --------------------------------------------------------------------------------------------
// Adaptive cross-hatching: ink lines on white paper. The gap doubles in each of four tone
// bands (gap 1 in the darkest quarter of intensity, 8 in the brightest), so lighter regions
// get fewer lines. Scale the result to the object: qmap { QMap_Hatch(0.2, rgb 0) scale 0.05 }.
// Usage: QMap_Hatch(Density, Ink)
//    Density   fraction of the gap each slab covers in the darkest band, in (0, 1]
//    Ink       colour of the marks, e.g. rgb 0
#macro QMap_Hatch(Density, Ink)
   #if (Density <= 0 | Density > 1)
      #error concat("QMap_Hatch: Density must be in (0, 1], got ", str(Density, 0, -1), "\n")
   #end
   qmap {
      gap 1  gap_base 2  gap_bands 4
      width Density
      marks { QM_MARK_CROSS_HATCH }
      in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
   }
#end

// --------------------------------------------------------------------------------------------
// A style between two hatching styles A and B: gap, width and ink colour are interpolated
// linearly by T (T = 0 gives exactly A, T = 1 exactly B), e.g. to fade a style over an
// animation with T = clock. Cross-hatch marks, white paper, no adaptation.
// Usage: QMap_Blend(A_Gap, A_Width, A_Ink, B_Gap, B_Width, B_Ink, T)
//    A_Gap     gap of style A, > 0
//    A_Width   slab width of style A, >= 0
//    A_Ink     ink colour of style A
//    B_Gap     gap of style B, > 0
//    B_Width   slab width of style B, >= 0
//    B_Ink     ink colour of style B
//    T         blend factor in [0, 1]: 0 is A, 1 is B
#macro QMap_Blend(A_Gap, A_Width, A_Ink, B_Gap, B_Width, B_Ink, T)
   #if (T < 0 | T > 1)
      #error concat("QMap_Blend: T must be in [0, 1], got ", str(T, 0, -1), "\n")
   #end
   #if (A_Gap <= 0 | B_Gap <= 0)
      #error "QMap_Blend: A_Gap and B_Gap must be greater than 0\n"
   #end
   #if (A_Width < 0 | B_Width < 0)
      #error "QMap_Blend: A_Width and B_Width must not be negative\n"
   #end
   #local QMap_Blend_Ink_A = color A_Ink;
   #local QMap_Blend_Ink_B = color B_Ink;
   qmap {
      gap   (1 - T) * A_Gap   + T * B_Gap
      width (1 - T) * A_Width + T * B_Width
      marks { QM_MARK_CROSS_HATCH }
      in  { color QMap_Blend_Ink_A * (1 - T) + QMap_Blend_Ink_B * T
            operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
   }
#end

// ============================================================================================
// QMap_Image: Q-mapping a picture or a video frame (the paper's Fig. 14 video, issue 9).
// Used by tools/qmap-video; also usable on its own, e.g. as a whole scene file:
//
//     #include "qmap_styles.inc"
//     QMap_Image("photo.png", QMap_F_Cross_Hatch)
//
//     povray-qmap scene.pov +W640 +H480 File_Gamma=1.0
//
// The picture is shown as a flat, unlit surface (emission 1, ambient 0, diffuse 0, no
// specular, no reflection; the style's other finish items and its whole Q-map stack are
// kept), so L = D = the image's colour, and the intensity I that adapts the marks is
// max(r, g, b) of the pixel as stored in the file (read with gamma 1.0; render with
// File_Gamma=1.0 to write colours back unchanged, as qmap-video does). An orthographic
// camera covers the whole render; the picture keeps its own aspect ratio (max_extent of its
// image_map) and is centred, the rest of the frame showing the background.
//
// Coordinates (before the style's own transforms): output pixel (x, y), x to the right and
// y down from the render's top-left corner, one unit per output pixel, of frame Frame is the
// point (x, y, Frame * Time_Scale). The style is then scaled by Mark_Scale, i.e. one unit of
// the style (tuned for objects about 1 unit across, marks 0.04 - 0.12 apart) spans Mark_Scale
// pixels. Marks are therefore fixed in (x, y, t): with Time_Scale 0 (the default of
// QMap_Image) a pixel whose colour does not change keeps exactly the same marks in every
// frame; with Time_Scale > 0 styles whose texture varies along z (squiggle, fracture, noise,
// slab normals with a z component, width_adjust off) evolve slowly in time, and styles that
// do not (e.g. QMap_F_Cross_Hatch, QMap_F_Half_Tone) are unaffected.
// It emits `global_settings { assumed_gamma 1.0 }`, a camera and the object.
// --------------------------------------------------------------------------------------------

// The image_map pigment of File, the type chosen by the file's extension (png, jpg/jpeg,
// tif/tiff, tga, ppm, pgm, gif, exr, hdr, iff, bmp), read with gamma 1.0: the stored values.
// Usage: QMap_Image_Pigment(File)
//    File      the image's file name (a string)
#macro QMap_Image_Pigment(File)
   #local QMap_Image_Dot = 0;
   #local QMap_Image_I = strlen(File);
   #while (QMap_Image_I > 0 & QMap_Image_Dot = 0)
      #if (strcmp(substr(File, QMap_Image_I, 1), ".") = 0)
         #local QMap_Image_Dot = QMap_Image_I;
      #end
      #local QMap_Image_I = QMap_Image_I - 1;
   #end
   #if (QMap_Image_Dot = 0 | QMap_Image_Dot = strlen(File))
      #error concat("QMap_Image: File \"", File, "\" has no extension to tell its type\n")
   #end
   #local QMap_Image_Ext = strlwr(substr(File, QMap_Image_Dot + 1, strlen(File) - QMap_Image_Dot));
   pigment {
      #switch (0)
         #case (strcmp(QMap_Image_Ext, "png"))  image_map { png  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "jpg"))
         #case (strcmp(QMap_Image_Ext, "jpeg")) image_map { jpeg File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "tif"))
         #case (strcmp(QMap_Image_Ext, "tiff")) image_map { tiff File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "tga"))  image_map { tga  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "ppm"))  image_map { ppm  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "pgm"))  image_map { pgm  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "gif"))  image_map { gif  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "exr"))  image_map { exr  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "hdr"))  image_map { hdr  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "iff"))  image_map { iff  File gamma 1.0 once } #break
         #case (strcmp(QMap_Image_Ext, "bmp"))  image_map { bmp  File gamma 1.0 once } #break
         #else
            #error concat("QMap_Image: File \"", File, "\" is of an unknown type \".",
                          QMap_Image_Ext, "\" (png, jpg, tif, tga, ppm, pgm, gif, exr, hdr, ",
                          "iff, bmp; convert other formats with qmap-video or oiiotool)\n")
      #end
   }
#end

// The picture File drawn in the style Finish as frame Frame of a clip: camera, object and
// assumed_gamma (see the section's header for the coordinates).
// Usage: QMap_Image_Frame(File, Finish, Frame, Time_Scale, Mark_Scale)
//    File        the image's file name (a string; see QMap_Image_Pigment for the types)
//    Finish      a finish identifier holding the style, e.g. QMap_F_Cross_Hatch
//    Frame       the frame number, >= 0 (the Q-map point's z is Frame * Time_Scale)
//    Time_Scale  pixels of Q-map z per frame, >= 0 (0: marks depend on x, y only)
//    Mark_Scale  pixels per unit of the style, > 0 (100: QMap_F_Cross_Hatch's lines 5 px
//                apart in the darkest band)
#macro QMap_Image_Frame(File, Finish, Frame, Time_Scale, Mark_Scale)
   #if (Frame < 0)
      #error concat("QMap_Image_Frame: Frame must be >= 0, got ", str(Frame, 0, -1), "\n")
   #end
   #if (Time_Scale < 0)
      #error concat("QMap_Image_Frame: Time_Scale must be >= 0, got ",
                    str(Time_Scale, 0, -1), "\n")
   #end
   #if (Mark_Scale <= 0)
      #error concat("QMap_Image_Frame: Mark_Scale must be > 0, got ",
                    str(Mark_Scale, 0, -1), "\n")
   #end
   #local QMap_Image_P = QMap_Image_Pigment(File)
   #local QMap_Image_Res = max_extent(QMap_Image_P);   // the image's size in its pixels
   #if (QMap_Image_Res.x < 1 | QMap_Image_Res.y < 1)
      #error concat("QMap_Image_Frame: cannot tell the size of \"", File, "\"\n")
   #end
   #local QMap_Image_W = image_width;                  // the render's size: the unit is
   #local QMap_Image_H = image_height;                 // one output pixel
   // the largest rectangle of the image's aspect that fits the render, centred
   #local QMap_Image_Fit = min(QMap_Image_W / QMap_Image_Res.x, QMap_Image_H / QMap_Image_Res.y);
   #local QMap_Image_Pw = QMap_Image_Res.x * QMap_Image_Fit;
   #local QMap_Image_Ph = QMap_Image_Res.y * QMap_Image_Fit;
   #if (abs(QMap_Image_Pw - QMap_Image_W) < 0.5) #local QMap_Image_Pw = QMap_Image_W; #end
   #if (abs(QMap_Image_Ph - QMap_Image_H) < 0.5) #local QMap_Image_Ph = QMap_Image_H; #end
   #local QMap_Image_X0 = (QMap_Image_W - QMap_Image_Pw) / 2;
   #local QMap_Image_Y0 = (QMap_Image_H - QMap_Image_Ph) / 2;

   global_settings { assumed_gamma 1.0 }
   // World: x right, y up, the render's top-left corner at the origin, so image space
   // (y down) is world space mirrored by scale <1, -1, 1>.
   camera {
      orthographic
      location <QMap_Image_W / 2, -QMap_Image_H / 2, -10>
      direction z
      right QMap_Image_W * x
      up    QMap_Image_H * y
   }
   box {
      <QMap_Image_X0, -(QMap_Image_Y0 + QMap_Image_Ph), 0>,
      <QMap_Image_X0 + QMap_Image_Pw, -QMap_Image_Y0, 1>
      texture {
         // the image on the unit square (top row at v = 1) -> image space, in style units
         pigment {
            QMap_Image_P
            scale <1, -1, 1> translate y
            scale <QMap_Image_Pw, QMap_Image_Ph, 1> translate <QMap_Image_X0, QMap_Image_Y0, 0>
            scale 1 / Mark_Scale
         }
         finish {
            Finish
            emission 1 ambient 0 diffuse 0 specular 0 phong 0 reflection 0 crand 0
         }
         scale Mark_Scale                        // style units -> pixels
         translate <0, 0, -Frame * Time_Scale>   // the point's Q-map z = Frame * Time_Scale
         scale <1, -1, 1>                        // image space (y down) -> world
      }
      no_shadow
   }
#end

// The picture File drawn in the style Finish, as a whole scene: frame frame_number (0 for a
// still), Time_Scale 0, Mark_Scale 100; see QMap_Image_Frame for the other values.
// Usage: QMap_Image(File, Finish)
//    File      the image's file name (a string)
//    Finish    a finish identifier holding the style, e.g. QMap_F_Cross_Hatch
#macro QMap_Image(File, Finish)
   QMap_Image_Frame(File, Finish, frame_number, 0, 100)
#end
// ============================================================================================
// End of QMap_Image
// ============================================================================================

#version QMap_Inc_Temp;
#end
