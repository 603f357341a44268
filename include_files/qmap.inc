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
//    `marks { ... }`, the identifier QMap_Photoreal, or the macros QMap_Cross_Hatch_Block()
//    and QMap_Blend(), which expand to a qmap block, e.g.
//
//        finish { diffuse 0.8 QMap_Cross_Hatch_Block(0.2, rgb 0) }
//        finish { diffuse 0.8 qmap { QMap_Photoreal } }
//
//    The operator indices and the mark-expression rule are fixed by the scene-language
//    contract (docs: the qmap block); this file only names them. Whole styles (finishes)
//    are in qmap_styles.inc, the QMap_Image* scene macros in qmap_image.inc (which this
//    file includes, for scenes written before they moved there).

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
// Adaptive cross-hatching: ink lines in up to three directions on white paper, as a qmap
// block (the finish style QMap_Cross_Hatch of qmap_styles.inc is a similar whole finish).
// The gap doubles in each of four tone bands (gap 1 in the darkest quarter of intensity, 8 in
// the brightest), so lighter regions get fewer lines. Scale the result to the object:
// qmap { QMap_Cross_Hatch_Block(0.2, rgb 0) scale 0.05 }.
// Usage: QMap_Cross_Hatch_Block(Density, Ink)
//    Density   fraction of the gap each slab covers in the darkest band, in (0, 1]
//    Ink       colour of the marks, e.g. rgb 0
#macro QMap_Cross_Hatch_Block(Density, Ink)
   #if (Density <= 0 | Density > 1)
      #error concat("QMap_Cross_Hatch_Block: Density must be in (0, 1], got ",
                    QMap_Str(Density), "\n")
   #end
   qmap {
      gap 1  gap_base 2  gap_bands 4
      width Density
      marks { QM_MARK_CROSS_HATCH }
      in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
   }
#end

// Deprecated: the old name of QMap_Cross_Hatch_Block (it draws cross-hatching, unlike
// QMap_F_Hatch, whose new name is QMap_F_Parallel_Hatch). The same Q-map, with a warning.
// Usage: QMap_Hatch(Density, Ink)
#macro QMap_Hatch(Density, Ink)
   #warning concat("QMap_Hatch is deprecated: use QMap_Cross_Hatch_Block, ",
                   "the same cross-hatching qmap block\n")
   #if (Density <= 0 | Density > 1)
      #error concat("QMap_Hatch: Density must be in (0, 1], got ", QMap_Str(Density), "\n")
   #end
   QMap_Cross_Hatch_Block(Density, Ink)
#end

// --------------------------------------------------------------------------------------------
// A style between two hatching styles A and B: gap, width and ink colour are interpolated
// linearly by T (T = 0 gives exactly A, T = 1 exactly B), e.g. to fade a style over an
// animation with T = clock. Cross-hatch marks, white paper, no adaptation. For any two Q-maps
// (declared identifiers, qmap blocks, or library styles: squiggles, fractures, slab sets,
// colours and opacities interpolated too) write qmap { blend A, B, T } instead
// (docs/qmap-reference.md section 8.1).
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
      #error concat("QMap_Blend: T must be in [0, 1], got ", QMap_Str(T), "\n")
   #end
   #if (A_Gap <= 0 | B_Gap <= 0)
      #error concat("QMap_Blend: A_Gap and B_Gap must be greater than 0, got ", QMap_Str(A_Gap),
                    " and ", QMap_Str(B_Gap), "\n")
   #end
   #if (A_Width < 0 | B_Width < 0)
      #error concat("QMap_Blend: A_Width and B_Width must not be negative, got ",
                    QMap_Str(A_Width), " and ", QMap_Str(B_Width), "\n")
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

// --------------------------------------------------------------------------------------------
// Compatibility: the QMap_Image* macros (a picture or video frame drawn in a style, a whole
// scene with camera and global_settings) moved to qmap_image.inc; including it here keeps
// scenes that include only qmap.inc (or qmap_styles.inc) and call them working.
// --------------------------------------------------------------------------------------------
#include "qmap_image.inc"

#version QMap_Inc_Temp;
#end
