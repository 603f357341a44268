// This work is licensed under the Creative Commons Attribution-ShareAlike 3.0 Unported License.
// To view a copy of this license, visit http://creativecommons.org/licenses/by-sa/3.0/ or send a
// letter to Creative Commons, 444 Castro Street, Suite 900, Mountain View, California, 94041, USA.

//    Persistence of Vision Ray Tracer version 3.7 Include File (povray-qmap)
//    File: qmap_styles.inc
//    Last updated: 2026.12.24
//    Description: a library of Q-map drawing styles for povray-qmap, after the styles of
//                 P. Hall, "Nonphotorealistic Rendering by Q-mapping", CGF 18(1), 1999
//                 (Figs. 2, 10, 11, 13, 14): hatching, half-tone, pen-and-ink, ink wash,
//                 pastel, copperplate engraving, wood, marble, fur, toon bands, cut-aways, ...
//
//    Usage: #include "qmap_styles.inc" (it includes qmap.inc), then use a style finish
//    identifier QMap_F_<Name> or a style macro QMap_<Name>(...), which expands to a whole
//    `finish { }` (ordinary finish items plus one or more qmap blocks):
//
//        sphere { 0, 1 pigment { rgb <1, 0.6, 0.3> } finish { QMap_F_Cross_Hatch } }
//        sphere { 0, 1 pigment { rgb <1, 0.6, 0.3> } QMap_Cross_Hatch(0.3, rgb 0, 0.04) }
//        #declare My_Finish = QMap_Sci_Vis(0.25, 0.05);
//
//    Mark size: every identifier is tuned for objects about 1 unit across (the reference
//    sphere of the contact sheet has radius 1): the marks are about 0.04 - 0.1 units apart.
//    For other sizes use the macro's Scale parameter, or scale the texture, which scales the
//    Q-maps with it: texture { pigment { .. } finish { QMap_F_Parallel_Hatch } scale 3 }.
//    Styles that use the diffuse colour D (sci-vis, ink wash, pastel, toon, pop-art, ...)
//    show the object's pigment; the ink-on-paper styles ignore it except through the
//    intensity I that adapts the marks (darker pigments get more ink).
//    Every style is described, with its parameters, in docs/styles.md, and shown in
//    scenes/gallery/contact_sheet.pov. Line styles QMap_Lines*(...) expand to a `lines { }`
//    block for a finish: finish { QMap_F_Cross_Hatch QMap_Lines_Ink() }.
//
//    Index. Every style, line style and identifier of this file, with the section it is in
//    ("1." to "26." are the styles' sections, the others are named by their headings). Each
//    style has a finish identifier QMap_F_<Name> and a macro QMap_<Name>(...) of one name,
//    whose parameters its section gives (and docs/styles.md); ctest docs.styles_index checks
//    this index against the file.
//
//    Sec. Identifier              Macro                  Draws
//     1.  QMap_F_Photoreal        -                      the stock render, the start of a stack
//     2.  QMap_F_Cross_Hatch      QMap_Cross_Hatch       black cross-hatching, sparse in the light
//     3.  QMap_F_Parallel_Hatch   QMap_Parallel_Hatch    parallel lines that swell in the dark
//     4.  QMap_F_Half_Tone        QMap_Half_Tone         dots on a 45 degree screen
//     5.  QMap_F_Pen_And_Ink      QMap_Pen_And_Ink       sepia pen drawing on cream (Fig. 11)
//     6.  QMap_F_Ink_Wash         QMap_Ink_Wash          the flat colour under wobbly ink washes
//     7.  QMap_F_Pastel           QMap_Pastel            pale, chalky broken strokes
//     8.  QMap_F_Copperplate      QMap_Copperplate       engraved lines swelling in the dark
//     9.  QMap_F_Scribble         QMap_Scribble          blue ballpoint scribble (squiggle)
//    10.  QMap_F_Stipple          QMap_Stipple           hatching fractured into dots and fragments
//    11.  QMap_F_Wood             QMap_Wood              wood grain over the photoreal surface
//    12.  QMap_F_Marble           QMap_Marble            white veins, figure and ground reversed
//    13.  QMap_F_Fur              QMap_Fur               brown fur with glinting hairs (Fig. 13)
//    14.  QMap_F_Toon             QMap_Toon              flat cartoon bands
//    15.  QMap_F_Highlight        QMap_Highlight         photoreal, white hatching in the light
//    16.  QMap_F_Reversed_Shadow  QMap_Reversed_Shadow   white lines on black, dense in the shadow
//    17.  QMap_F_Tinted_Shadow    QMap_Tinted_Shadow     photoreal, a green hatched shadow
//    18.  QMap_F_Cut_Away         QMap_Cut_Away          a photoreal cage whose holes show behind
//    19.  QMap_F_Sci_Vis          QMap_Sci_Vis           flat colour, hatching as the shape cue
//    20.  QMap_F_Pop_Art          QMap_Pop_Art           Ben-Day dots of the flat colour
//    21.  QMap_F_Weave            QMap_Weave             a basket-weave checker of the colour
//    22.  QMap_F_Blueprint        QMap_Blueprint         white construction lines on blue
//    23.  QMap_F_Charcoal         QMap_Charcoal          soft broken strokes on grey paper
//    24.  QMap_F_Line_Engraving   QMap_Line_Engraving    an engraving screen thresholded by tone
//    25.  QMap_F_Tonal_Art_Map    QMap_Tonal_Art_Map     hand-drawn strokes (qmap_strokes.png)
//    26.  QMap_F_Crackle_Stipple  QMap_Crackle_Stipple   round dots at crackle's feature points
//
//    Section          Identifier or macro            What it is
//    Tone             QMap_Style_Tone                on (default): the ink styles carry the tone
//                     QMap_Style_Tone_Gamma          their target lum(L)^gamma, 1 by default
//    Size             QMap_Style_Screen_Gap          their marks' spacing on the image (0.01)
//    Argument checks  QMap_Styles_Check_Scale()      internal: Scale > 0, else #error
//                     QMap_Styles_Check_Unit()       internal: a value in (0, 1], else #error
//    Binary textures  QMap_Engraving_Screen(x,y,z)   an engraving's line screen, uniform on [0, 1]
//    from patterns    QMap_Tone_Ramp(U,Base,Bands)   U mapped to Base^((Bands + 1)(1 - U))
//    25. (in it)      QMap_Strokes_Fn(x,y,z)         the stroke texture qmap_strokes.png
//    Line styles      QMap_Lines()                   profile, inner, boundary lines in one ink
//                     QMap_Lines_Ink()               black, the profile twice the creases
//                     QMap_Lines_Heavy()             a bold outline, light creases
//                     QMap_Lines_Shadow()            lines that thicken in shadow
//                     QMap_Lines_Dashed()            dashes that stay on the object
//                     QMap_Styles_Check_Line_Width() internal: a width in 0..0.1, else #error
//    The list         QMap_Styles_Count              the number of styles
//                     QMap_Styles[]                  their finishes, in the order above
//                     QMap_Style_Names[]             their names ("Cross_Hatch", ...)
//                     QMap_Styles_List()             the one list both arrays are made from
//                     QMap_Styles_Entry()            internal: one line of that list
//    Deprecated       QMap_F_Hatch                   QMap_F_Parallel_Hatch (an identifier)
//                     QMap_Hatch_Lines()             QMap_Parallel_Hatch (warns once)
//                     QMap_Engraving()               QMap_Copperplate (warns once)

#ifndef(QMap_Styles_Inc_Temp)
#declare QMap_Styles_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
   #debug "including qmap_styles.inc\n"
#end

#include "qmap.inc"

// --------------------------------------------------------------------------------------------
// Tone: the ink-on-paper styles (Cross_Hatch, Parallel_Hatch, Half_Tone, Pen_And_Ink,
// Copperplate, Scribble, Stipple, Charcoal, Line_Engraving, Tonal_Art_Map, Crackle_Stipple) are
// tone-true (`tone`, docs/qmap-reference.md section 5.10): their marks' in-share is solved so
// that, seen from afar, the drawing has the luminance of the light L (linear light); their
// widths then only weigh the slab sets against each other. Declare before including this file
//    #declare QMap_Style_Tone = off;
// for the paper's Eq. 9, the widths as written.
// --------------------------------------------------------------------------------------------
#ifndef (QMap_Style_Tone)
   #declare QMap_Style_Tone = on;
#end
// Their target is lum(L)^QMap_Style_Tone_Gamma (tone_gamma): above 1 darker drawings, below 1
// lighter ones, as an illustrator who leaves more paper draws; 1, the default, is the photo's.
#ifndef (QMap_Style_Tone_Gamma)
   #declare QMap_Style_Tone_Gamma = 1;
#end
// Size: the slab-drawn ink styles (Cross_Hatch, Parallel_Hatch, Half_Tone, Pen_And_Ink,
// Copperplate, Scribble, Stipple, Charcoal) keep their marks' size on the image whatever the
// object's size, with the marks fixed on the object (`screen_gap`, docs/qmap-reference.md
// section 5.9: nested octaves of the object-space marks): their darkest lines are
// QMap_Style_Screen_Gap of the image width apart, by default 0.01 (6.4 pixels at 640 across)
// and never under 6 pixels (0.0375 at 160 across, where 0.01 would crowd them into grey);
// Scale then sets only where the octaves fall. Declare before including this file
//    #declare QMap_Style_Screen_Gap = 0;
// for marks fixed to the object alone, Scale units apart (and so sized with the object). The
// pattern styles are sized by Scale alone (screen_gap applies to slab sets only).
#ifndef (QMap_Style_Screen_Gap)  // 0.01 of the width, and at least 6 pixels
   #declare QMap_Style_Screen_Gap = max(0.01, 6 / image_width);
#end

// --------------------------------------------------------------------------------------------
// Argument checks shared by the macros (internal).
// --------------------------------------------------------------------------------------------
#macro QMap_Styles_Check_Scale(Macro_Name, Scale)
   #if (Scale <= 0)
      #error concat(Macro_Name, ": Scale must be > 0, got ", QMap_Str(Scale), "\n")
   #end
#end

#macro QMap_Styles_Check_Unit(Macro_Name, Param_Name, Value)
   #if (Value <= 0 | Value > 1)
      #error concat(Macro_Name, ": ", Param_Name, " must be in (0, 1], got ",
                    QMap_Str(Value), "\n")
   #end
#end

// ============================================================================================
// 1. Photoreal: the Q-map that reproduces the stock render (in and out: B_ALONE, A_ALONE).
//    A useful start of a stack and the reference the other styles are measured against.
// ============================================================================================
#declare QMap_F_Photoreal =
   finish {
      ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02
      qmap { QMap_Photoreal }
   }

// ============================================================================================
// 2. Cross-hatch: black ink on white paper, up to three line directions. Gap adaptation:
//    the gap doubles in each of 4 intensity bands, so bright regions keep few lines.
// ============================================================================================
// Usage: QMap_Cross_Hatch(Density, Ink, Scale)
//    Density   fraction of the gap each line covers (line width / gap), in (0, 1], with
//              QMap_Style_Tone off; tone-true (the default), the tone sets the widths
//    Ink       colour of the lines, e.g. rgb 0
//    Scale     distance between the lines in the darkest band, world units, > 0 (with
//              QMap_Style_Screen_Gap = 0; by default the marks keep their size on the image)
#macro QMap_Cross_Hatch(Density, Ink, Scale)
   QMap_Styles_Check_Unit("QMap_Cross_Hatch", "Density", Density)
   QMap_Styles_Check_Scale("QMap_Cross_Hatch", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         #if (QMap_Style_Tone)  // the tone is carried by the widths: the gap spreads less
            gap 1  gap_base 1.25  gap_bands 4
         #else
            gap 1  gap_base 1.5  gap_bands 4
         #end
         width Density
         marks { QM_MARK_CROSS_HATCH }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Cross_Hatch = QMap_Cross_Hatch(0.25, rgb 0, 0.05)

// ============================================================================================
// 3. Parallel hatch: parallel lines of one direction (slab set normal <0.3, 1, 0.2>) whose
//    width swells in the dark (width adaptation, 5 bands), dark grey ink on white.
// ============================================================================================
// Usage: QMap_Parallel_Hatch(Width, Ink, Scale)
//    Width     line width in the darkest band, as a fraction of the gap, in (0, 1]
//    Ink       colour of the lines
//    Scale     distance between the lines, world units, > 0
#macro QMap_Parallel_Hatch(Width, Ink, Scale)
   QMap_Styles_Check_Unit("QMap_Parallel_Hatch", "Width", Width)
   QMap_Styles_Check_Scale("QMap_Parallel_Hatch", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         slab_set { normal <0.3, 1, 0.2> }
         gap 1
         width Width  width_base 1.6  width_bands 5
         marks { QM_MARK1_SET0 }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Parallel_Hatch = QMap_Parallel_Hatch(0.8, rgb 0.1, 0.07)

// ============================================================================================
// 4. Half-tone: black dots on white (mark "0001" of two slab sets), larger in the dark
//    (width adaptation, 5 bands); without width adjustment, so the dots stay square.
// ============================================================================================
// Usage: QMap_Half_Tone(Dot, Ink, Scale)
//    Dot       dot size in the darkest band, as a fraction of the dot spacing, in (0, 1]
//    Ink       colour of the dots
//    Scale     dot spacing, world units, > 0
#macro QMap_Half_Tone(Dot, Ink, Scale)
   QMap_Styles_Check_Unit("QMap_Half_Tone", "Dot", Dot)
   QMap_Styles_Check_Scale("QMap_Half_Tone", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         rotate <0, 0, 45>
         slab_set { normal x }
         slab_set { normal y }
         width_adjust off
         gap 1
         width Dot  width_base 1.45  width_bands 5
         marks { QM_MARK2_AND }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Half_Tone = QMap_Half_Tone(0.95, rgb 0, 0.07)

// ============================================================================================
// 5. Pen-and-ink (Fig. 11): a disciplined illustration. The mark expression changes with
//    intensity (three directions, two, one, none) and a light squiggle makes the lines
//    look hand drawn. Sepia ink on cream paper.
// ============================================================================================
// Usage: QMap_Pen_And_Ink(Ink, Paper, Scale)
//    Ink       colour of the lines
//    Paper     colour of the paper (out of the marks)
//    Scale     distance between the lines, world units, > 0
#macro QMap_Pen_And_Ink(Ink, Paper, Scale)
   QMap_Styles_Check_Scale("QMap_Pen_And_Ink", Scale)
   finish {
      ambient 0.1 diffuse 0.85
      qmap {
         scale Scale
         squiggle { amplitude 0.12 wavelength 9
                    amplitude_noise { range <0.3, 1.5> samples 6 period 40 seed 11 } }
         gap 1  gap_base 1.2  gap_bands 5
         width 0.25
         #if (QMap_Style_Tone)  // the lightest band too carries the tone: one direction
            marks { "01111111", "00111111", "00111111", "00001111", "00001111", "00001111" }
         #else
            marks { "01111111", "00111111", "00111111", "00001111", "00001111", "00000000" }
         #end
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color Paper  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Pen_And_Ink = QMap_Pen_And_Ink(rgb <0.18, 0.1, 0.04>, rgb <1, 0.97, 0.88>, 0.05)

// ============================================================================================
// 6. Ink wash (Fig. 14, small coloured bottle): the flat diffuse colour D where out
//    (operators A_ALONE, B_ALONE give Y' = D), translucent dark ink laid over D where in
//    (A_ALONE, A_OVER_B). Broad, wobbly bands that widen in the dark; solid in the darkest.
// ============================================================================================
// Usage: QMap_Ink_Wash(Ink, Strength, Scale)
//    Ink       colour of the wash
//    Strength  opacity of one wash over the diffuse colour, in (0, 1]
//    Scale     distance between the wash bands, world units, > 0
#macro QMap_Ink_Wash(Ink, Strength, Scale)
   QMap_Styles_Check_Unit("QMap_Ink_Wash", "Strength", Strength)
   QMap_Styles_Check_Scale("QMap_Ink_Wash", Scale)
   #local QMap_Ink_Wash_C = color Ink;
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         squiggle { amplitude 0.35 wavelength 5
                    amplitude_noise { range <0.5, 1.5> samples 4 period 20 seed 5 } }
         slab_set { normal <0.2, 1, 0> }
         slab_set { normal <1, -0.3, 0.4> }
         gap 1
         width 0.8  width_base 1.5  width_bands 4
         marks { "1111", "0111", "0101", "0000" }
         in  { color rgbt <QMap_Ink_Wash_C.red, QMap_Ink_Wash_C.green, QMap_Ink_Wash_C.blue,
                           1 - Strength>
               operators QM_A_ALONE, QM_A_OVER_B }
         out { operators QM_A_ALONE, QM_B_ALONE }
      }
   }
#end
#declare QMap_F_Ink_Wash = QMap_Ink_Wash(rgb <0.05, 0.06, 0.15>, 0.6, 0.12)

// ============================================================================================
// 7. Pastel (Fig. 14, large bottle): chalky strokes. Out: translucent cream over the flat
//    diffuse colour (A_ALONE, A_OVER_B); in: translucent white over the lit colour
//    (A_OVER_B, A_ALONE), so the strokes carry the shading and the paper tone shows through.
// ============================================================================================
// Usage: QMap_Pastel(Chalk, Opacity, Scale)
//    Chalk     colour of the chalk strokes
//    Opacity   opacity of the strokes over the lit colour, in (0, 1]
//    Scale     stroke spacing, world units, > 0
#macro QMap_Pastel(Chalk, Opacity, Scale)
   QMap_Styles_Check_Unit("QMap_Pastel", "Opacity", Opacity)
   QMap_Styles_Check_Scale("QMap_Pastel", Scale)
   #local QMap_Pastel_C = color Chalk;
   finish {
      ambient 0.15 diffuse 0.75
      qmap {
         scale Scale
         squiggle { amplitude 0.25 wavelength 3
                    amplitude_noise  { range <0.2, 1.6> samples 5 period 12 seed 7 }
                    wavelength_noise { range <0.7, 1.3> samples 5 period 12 seed 8 } }
         fracture { angle 12 period 6 samples 3 seed 9 }
         gap 1  gap_base 1.4  gap_bands 4
         width 0.45
         marks { QM_MARK_CROSS_HATCH }
         in  { color rgbt <QMap_Pastel_C.red, QMap_Pastel_C.green, QMap_Pastel_C.blue,
                           1 - Opacity>
               operators QM_A_OVER_B, QM_A_ALONE }
         out { color rgbt <1, 0.96, 0.88, 0.7>  operators QM_A_ALONE, QM_A_OVER_B }
      }
   }
#end
#declare QMap_F_Pastel = QMap_Pastel(rgb <1, 1, 0.95>, 0.55, 0.08)

// ============================================================================================
// 8. Copperplate engraving: two line sets at odd angles whose width swells strongly in the
//    dark (width adaptation, 6 bands); the second set only crosses in the darker half.
//    A long, low squiggle bends the lines like a burin. Brown-black on warm paper.
// ============================================================================================
// Usage: QMap_Copperplate(Ink, Paper, Scale)
//    Ink       colour of the engraved lines
//    Paper     colour of the paper
//    Scale     line spacing, world units, > 0
#macro QMap_Copperplate(Ink, Paper, Scale)
   QMap_Styles_Check_Scale("QMap_Copperplate", Scale)
   finish {
      ambient 0.1 diffuse 0.85
      qmap {
         scale Scale
         squiggle { amplitude 0.3 wavelength 14 }
         slab_set { normal <-0.4, 1, 0.1> }
         slab_set { normal <1, 0.5, 0.3> }
         gap 1
         width 0.75  width_base 1.45  width_bands 6
         marks { "0111", "0111", "0101", "0101", "0101", "0101" }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color Paper  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Copperplate = QMap_Copperplate(rgb <0.12, 0.07, 0.04>, rgb <0.95, 0.9, 0.78>, 0.045)

// ============================================================================================
// 9. Scribble (squiggle, Eq. 5-6, Fig. 7): ballpoint-blue cross-hatching bent by a strong,
//    noisy squiggle, as if scribbled quickly.
// ============================================================================================
// Usage: QMap_Scribble(Amplitude, Ink, Scale)
//    Amplitude squiggle amplitude, in gaps (0 = straight lines), >= 0
//    Ink       colour of the lines
//    Scale     line spacing, world units, > 0
#macro QMap_Scribble(Amplitude, Ink, Scale)
   #if (Amplitude < 0)
      #error concat("QMap_Scribble: Amplitude must be >= 0, got ", QMap_Str(Amplitude), "\n")
   #end
   QMap_Styles_Check_Scale("QMap_Scribble", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         squiggle { amplitude Amplitude wavelength 2.5
                    amplitude_noise  { range <0.4, 1.6> samples 8 period 16 seed 3 }
                    wavelength_noise { range <0.6, 1.4> samples 8 period 16 seed 4 } }
         gap 1  gap_base 1.6  gap_bands 4
         width 0.22
         marks { QM_MARK_CROSS_HATCH, QM_MARK_CROSS_HATCH, "00111111", "00001111" }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Scribble = QMap_Scribble(0.9, rgb <0.05, 0.1, 0.55>, 0.06)

// ============================================================================================
// 10. Stipple (fracture, Eq. 7): fine cross-hatching broken by the multi-valued transform
//     into short, scattered, rotated fragments; their density follows the tone.
// ============================================================================================
// Usage: QMap_Stipple(Ink, Angle, Scale)
//    Ink       colour of the stipple marks
//    Angle     fracture angle theta in degrees, in 0..180
//    Scale     mark spacing, world units, > 0
#macro QMap_Stipple(Ink, Angle, Scale)
   #if (Angle < 0 | Angle > 180)
      #error concat("QMap_Stipple: Angle must be in 0..180, got ", QMap_Str(Angle), "\n")
   #end
   QMap_Styles_Check_Scale("QMap_Stipple", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         fracture { angle Angle period 2 samples 2 seed 21 }
         gap 1  gap_base 1.3  gap_bands 4
         width 0.45
         marks { "01111111", "00010111", "00010111", "00000001" }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Stipple = QMap_Stipple(rgb 0, 40, 0.05)

// ============================================================================================
// 11. Wood (Fig. 7, the table): grain lines from one slab set bent by a low squiggle,
//     blemishes from a mild fracture; translucent dark brown (in) and tan (out) laid over
//     the lit colour (A_OVER_B, A_ALONE), so the shading stays photoreal.
// ============================================================================================
// Usage: QMap_Wood(Dark, Light, Scale)
//    Dark      colour of the grain lines
//    Light     colour of the wood between them
//    Scale     grain spacing, world units, > 0
#macro QMap_Wood(Dark, Light, Scale)
   QMap_Styles_Check_Scale("QMap_Wood", Scale)
   #local QMap_Wood_D = color Dark;
   #local QMap_Wood_L = color Light;
   finish {
      ambient 0.15 diffuse 0.75 specular 0.2 roughness 0.05
      qmap {
         scale Scale
         squiggle { amplitude 0.6 wavelength 12
                    amplitude_noise  { range <0.3, 1.7> samples 4 period 30 seed 13 }
                    wavelength_noise { range <0.7, 1.3> samples 4 period 30 seed 14 } }
         fracture { angle 6 period 12 samples 2 seed 15 }
         slab_set { normal <1, 0.15, 0> }
         gap 1
         width 0.3  width_base 1.3  width_bands 3
         marks { QM_MARK1_SET0 }
         in  { color rgbt <QMap_Wood_D.red, QMap_Wood_D.green, QMap_Wood_D.blue, 0.25>
               operators QM_A_OVER_B, QM_A_ALONE }
         out { color rgbt <QMap_Wood_L.red, QMap_Wood_L.green, QMap_Wood_L.blue, 0.45>
               operators QM_A_OVER_B, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Wood = QMap_Wood(rgb <0.3, 0.12, 0.03>, rgb <0.85, 0.55, 0.28>, 0.06)

// ============================================================================================
// 12. Marble (Fig. 14, marble Venus): white and photoreal marks whose figure/ground relation
//     reverses between dark and light regions (two complementary mark expressions), the
//     veins made by a strong squiggle.
// ============================================================================================
// Usage: QMap_Marble(Vein, Scale)
//    Vein      colour of the white veins/ground, e.g. rgb 1
//    Scale     vein spacing, world units, > 0
#macro QMap_Marble(Vein, Scale)
   QMap_Styles_Check_Scale("QMap_Marble", Scale)
   finish {
      ambient 0.12 diffuse 0.75 specular 0.4 roughness 0.01
      qmap {
         scale Scale
         squiggle { amplitude 1.2 wavelength 4
                    amplitude_noise  { range <0.3, 1.5> samples 6 period 10 seed 31 }
                    wavelength_noise { range <0.6, 1.6> samples 6 period 10 seed 32 } }
         gap 1  width 0.3
         marks { "10010110", "01101001" }
         in  { color Vein  operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Marble = QMap_Marble(rgb 1, 0.12)

// ============================================================================================
// 13. Fur (Fig. 13, the fur hat): Q-map 1 lays transparent brown over the lit surface (out)
//     and black where in, broken into hairs by squiggle and fracture; Q-map 2 raises
//     restore_light where in, in the bright half only: small "mirrors" give the highlights.
// ============================================================================================
// Usage: QMap_Fur(Fur_Colour, Scale)
//    Fur_Colour  colour of the fur (used at opacity 0.7 over the lit surface)
//    Scale       hair spacing, world units, > 0
#macro QMap_Fur(Fur_Colour, Scale)
   QMap_Styles_Check_Scale("QMap_Fur", Scale)
   #local QMap_Fur_C = color Fur_Colour;
   finish {
      ambient 0.15 diffuse 0.75 specular 0.6 roughness 0.01
      qmap {
         scale Scale
         squiggle { amplitude 0.8 wavelength 1.5
                    amplitude_noise  { range <0.5, 1.5> samples 8 period 6 seed 41 }
                    wavelength_noise { range <0.5, 1.5> samples 8 period 6 seed 42 } }
         fracture { angle 35 period 3 samples 3 seed 43 }
         gap 1
         width 0.25  width_base 1.5  width_bands 3
         marks { QM_MARK_CROSS_HATCH, "00111111", "00001111" }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { color rgbt <QMap_Fur_C.red, QMap_Fur_C.green, QMap_Fur_C.blue, 0.3>
               operators QM_A_OVER_B, QM_A_ALONE }
      }
      qmap {
         scale Scale * 0.7
         squiggle { amplitude 0.5 wavelength 1.3 }
         fracture { angle 30 period 4 samples 4 seed 44 }
         gap 1  width 0.3
         marks { "00000000", "00000000", "00000111", "00011111" }
         in  { restore_light on  operators QM_B_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_B_ALONE }
      }
   }
#end
#declare QMap_F_Fur = QMap_Fur(rgb <0.45, 0.25, 0.1>, 0.05)

// ============================================================================================
// 14. Toon (Figs. 3, 14): flat cartoon bands. A color_map over the intensity I with
//     constant bands (black of opacity 0.5 / none / white of opacity 0.6) is laid over the
//     flat diffuse colour (A_ALONE, A_OVER_B); thin black lines in the darkest band.
// ============================================================================================
// Usage: QMap_Toon(Shadow_Level, Highlight_Level, Scale)
//    Shadow_Level     intensity below which the shadow band starts, in (0, 1]
//    Highlight_Level  intensity above which the highlight band starts, in (0, 1],
//                     > Shadow_Level
//    Scale            spacing of the lines in the darkest band, world units, > 0
#macro QMap_Toon(Shadow_Level, Highlight_Level, Scale)
   QMap_Styles_Check_Unit("QMap_Toon", "Shadow_Level", Shadow_Level)
   QMap_Styles_Check_Unit("QMap_Toon", "Highlight_Level", Highlight_Level)
   #if (Highlight_Level <= Shadow_Level)
      #error "QMap_Toon: Highlight_Level must be greater than Shadow_Level\n"
   #end
   QMap_Styles_Check_Scale("QMap_Toon", Scale)
   #local QMap_Toon_Map =
      color_map {
         [0                color rgbt <0, 0, 0, 0.45>]
         [Shadow_Level     color rgbt <0, 0, 0, 0.45>]
         [Shadow_Level     color rgbt <0, 0, 0, 1>]
         [Highlight_Level  color rgbt <0, 0, 0, 1>]
         [Highlight_Level  color rgbt <1, 1, 1, 0.35>]
         [1                color rgbt <1, 1, 1, 0.35>]
      }
   finish {
      ambient 0.15 diffuse 0.75 specular 0.5 roughness 0.01
      qmap {
         scale Scale
         slab_set { normal <1, 1, 0> }
         width 0.15
         marks { "01", "00", "00", "00", "00", "00", "00", "00" }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { color_map { QMap_Toon_Map }  operators QM_A_ALONE, QM_A_OVER_B }
      }
   }
#end
#declare QMap_F_Toon = QMap_Toon(0.55, 0.9, 0.06)

// ============================================================================================
// 15. Highlight (Fig. 13, retouched highlights): photoreal everywhere, white hatching only
//     in the bright half of intensity (I >= 0.5): white ink on the light.
// ============================================================================================
// Usage: QMap_Highlight(Ink, Scale)
//    Ink       colour of the highlight marks, e.g. rgb 1
//    Scale     line spacing, world units, > 0
#macro QMap_Highlight(Ink, Scale)
   QMap_Styles_Check_Scale("QMap_Highlight", Scale)
   finish {
      ambient 0.1 diffuse 0.7 specular 0.6 roughness 0.01
      qmap {
         scale Scale
         gap 1  width 0.35
         marks { "00000000", "01111111" }
         in  { color Ink  operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Highlight = QMap_Highlight(rgb 1, 0.04)

// ============================================================================================
// 16. Reversed shadow (Fig. 14, small bottle top right): white lines on black, denser in the
//     dark, so shadows look pale instead of dark.
// ============================================================================================
// Usage: QMap_Reversed_Shadow(Density, Ink, Scale)
//    Density   fraction of the gap each line covers, in (0, 1]
//    Ink       colour of the lines, e.g. rgb 1 (the ground is black)
//    Scale     distance between the lines in the darkest band, world units, > 0
#macro QMap_Reversed_Shadow(Density, Ink, Scale)
   QMap_Styles_Check_Unit("QMap_Reversed_Shadow", "Density", Density)
   QMap_Styles_Check_Scale("QMap_Reversed_Shadow", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         gap 1  gap_base 2  gap_bands 4
         width Density  width_base 1.3  width_bands 4
         marks { QM_MARK_CROSS_HATCH, QM_MARK_CROSS_HATCH, "00111111", "00001111" }
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Reversed_Shadow = QMap_Reversed_Shadow(0.3, rgb 1, 0.05)

// ============================================================================================
// 17. Tinted shadow (Fig. 13, the bottle's green shadow): photoreal, but the shadowed
//     regions are hatched with a translucent tint over the lit colour (A_OVER_B).
// ============================================================================================
// Usage: QMap_Tinted_Shadow(Tint, Scale)
//    Tint      colour of the shadow tint (used at opacity 0.6)
//    Scale     line spacing, world units, > 0
#macro QMap_Tinted_Shadow(Tint, Scale)
   QMap_Styles_Check_Scale("QMap_Tinted_Shadow", Scale)
   #local QMap_Tinted_Shadow_C = color Tint;
   finish {
      ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02
      qmap {
         scale Scale
         gap 1  width 0.5
         marks { "11111111", "01111111", "00010111", "00000000", "00000000" }
         in  { color rgbt <QMap_Tinted_Shadow_C.red, QMap_Tinted_Shadow_C.green,
                           QMap_Tinted_Shadow_C.blue, 0.4>
               operators QM_A_OVER_B, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Tinted_Shadow = QMap_Tinted_Shadow(rgb <0.1, 0.75, 0.2>, 0.05)

// ============================================================================================
// 18. Cut-away (Fig. 14, Venus): the object is kept only inside wide slabs (photoreal
//     there); outside, the colour is rgbt <0,0,0,1>, opacity 0, so holes open and the back
//     faces and the scene behind show through (section 7 of the reference manual).
// ============================================================================================
// Usage: QMap_Cut_Away(Width, Scale)
//    Width     width of the kept bars, as a fraction of their spacing, in (0, 1]
//    Scale     bar spacing, world units, > 0
#macro QMap_Cut_Away(Width, Scale)
   QMap_Styles_Check_Unit("QMap_Cut_Away", "Width", Width)
   QMap_Styles_Check_Scale("QMap_Cut_Away", Scale)
   finish {
      ambient 0.12 diffuse 0.75 specular 0.35 roughness 0.02
      qmap {
         scale Scale
         width_adjust off
         gap 1  width Width
         marks { QM_MARK_CROSS_HATCH }
         in  { operators QM_B_ALONE, QM_A_ALONE }
         out { color rgbt <0, 0, 0, 1>  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Cut_Away = QMap_Cut_Away(0.3, 0.4)

// ============================================================================================
// 19. Sci-vis (Fig. 2): colour and shape cues separated. The diffuse colour D (the scalar
//     field, as a pigment) outside the marks, black hatching inside as the only shape cue.
// ============================================================================================
// Usage: QMap_Sci_Vis(Density, Scale)
//    Density   fraction of the gap each line covers, in (0, 1]
//    Scale     distance between the lines in the darkest band, world units, > 0
#macro QMap_Sci_Vis(Density, Scale)
   QMap_Styles_Check_Unit("QMap_Sci_Vis", "Density", Density)
   QMap_Styles_Check_Scale("QMap_Sci_Vis", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         gap 1  gap_base 2  gap_bands 4
         width Density
         marks { QM_MARK_CROSS_HATCH, QM_MARK_CROSS_HATCH, "00110011", "00000000" }
         in  { color rgb 0  operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_A_ALONE, QM_B_ALONE }
      }
   }
#end
#declare QMap_F_Sci_Vis = QMap_Sci_Vis(0.3, 0.05)

// ============================================================================================
// 20. Pop-art (Lichtenstein, Ben-Day dots): the flat diffuse colour in large round-ish dots
//     on white, solid in the darkest band, blank in the highlight; black in the deepest dark.
// ============================================================================================
// Usage: QMap_Pop_Art(Dot, Scale)
//    Dot       dot size as a fraction of the dot spacing, in (0, 1]
//    Scale     dot spacing, world units, > 0
#macro QMap_Pop_Art(Dot, Scale)
   QMap_Styles_Check_Unit("QMap_Pop_Art", "Dot", Dot)
   QMap_Styles_Check_Scale("QMap_Pop_Art", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         rotate <0, 0, 30>
         slab_set { normal x }
         slab_set { normal y }
         width_adjust off
         gap 1  width Dot
         marks { "1111", "0001", "0001", "0001", "0000" }
         in  { operators QM_A_ALONE, QM_B_ALONE }
         out { color rgb <1, 1, 0.94>  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Pop_Art = QMap_Pop_Art(0.6, 0.12)

// ============================================================================================
// 21. Weave: the parity mark expression "01101001" (in an odd number of slab sets) gives a
//     basket-weave; the lit colour in, the flat diffuse colour out.
// ============================================================================================
// Usage: QMap_Weave(Scale)
//    Scale     weave cell size, world units, > 0
#macro QMap_Weave(Scale)
   QMap_Styles_Check_Scale("QMap_Weave", Scale)
   finish {
      ambient 0.12 diffuse 0.75 specular 0.3 roughness 0.02
      qmap {
         scale Scale
         width_adjust off
         gap 1  width 0.5
         marks { QM_MARK_PARITY }
         in  { operators QM_B_ALONE, QM_A_ALONE }
         out { color rgbt <0, 0, 0, 0.5>  operators QM_A_ALONE, QM_A_OVER_B }
      }
   }
#end
#declare QMap_F_Weave = QMap_Weave(0.15)

// ============================================================================================
// 22. Blueprint: thin white construction lines on blueprint blue, a fixed grid whose line
//     count (not spacing) follows the tone: three directions in the dark, one in the light.
// ============================================================================================
// Usage: QMap_Blueprint(Paper, Scale)
//    Paper     colour of the blueprint paper, e.g. rgb <0.1, 0.25, 0.6>
//    Scale     line spacing, world units, > 0
#macro QMap_Blueprint(Paper, Scale)
   QMap_Styles_Check_Scale("QMap_Blueprint", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         gap 1  width 0.12
         marks { QM_MARK_CROSS_HATCH, "00111111", "00001111", "00001111" }
         in  { color rgb <0.92, 0.96, 1>  operators QM_A_ALONE, QM_A_ALONE }
         out { color Paper                operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Blueprint = QMap_Blueprint(rgb <0.1, 0.25, 0.6>, 0.1)

// ============================================================================================
// 23. Charcoal: soft dark strokes on grey paper, broken by squiggle and fracture, wider in
//     the dark (width adaptation); a second Q-map lifts white chalk in the highlight.
// ============================================================================================
// Usage: QMap_Charcoal(Paper, Scale)
//    Paper     colour of the paper, e.g. rgb 0.72
//    Scale     stroke spacing, world units, > 0
#macro QMap_Charcoal(Paper, Scale)
   QMap_Styles_Check_Scale("QMap_Charcoal", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         squiggle { amplitude 0.5 wavelength 6
                    amplitude_noise { range <0.2, 1.5> samples 6 period 18 seed 51 } }
         fracture { angle 20 period 4 samples 2 seed 52 }
         slab_set { normal <1, 1, 0> }
         slab_set { normal <1, -0.4, 0.2> }
         gap 1
         width 0.9  width_base 1.5  width_bands 4
         marks { "0111", "0101", "0101", "0000" }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         screen_gap QMap_Style_Screen_Gap
         in  { color rgb 0.12  operators QM_A_ALONE, QM_A_ALONE }
         out { color Paper     operators QM_A_ALONE, QM_A_ALONE }
      }
      qmap {
         scale Scale
         squiggle { amplitude 0.4 wavelength 5 }
         slab_set { normal <1, 1, 0> }
         gap 1  width 0.6
         marks { "00", "00", "00", "00", "01" }
         screen_gap QMap_Style_Screen_Gap
         in  { color rgb 0.97  operators QM_A_ALONE, QM_A_ALONE }
         out { operators QM_B_ALONE, QM_B_ALONE }
      }
   }
#end
#declare QMap_F_Charcoal = QMap_Charcoal(rgb 0.72, 0.06)

// ============================================================================================
// Binary textures from patterns (docs/qmap-reference.md section 15): a POV-Ray pattern in
// Q-map space, in where its value is below a threshold that adapts to the light. With a
// pattern whose values are uniform on [0, 1], the ink coverage at I is the threshold t(I)
// itself (tone by construction); the three styles below pass the pattern through
// QMap_Tone_Ramp so that coverage steps down as 1 - (k + 1) / (Bands + 1) over Bands bands,
// tracking 1 - I as hatching should.
// --------------------------------------------------------------------------------------------
// QMap_Engraving_Screen(x, y, z): the line screen of an engraving (after Ostromoukhov,
// "Digital facial engraving", 1999): a triangle wave across lines one unit apart that wave
// along x, uniform on [0, 1]; thresholded at t it gives lines t of the period wide.
#declare QMap_Engraving_Screen = function(x, y, z) {
   abs(2 * ((y + 0.2 * sin(1.3 * x + 0.4 * z)) - floor(y + 0.2 * sin(1.3 * x + 0.4 * z))) - 1)
}
// QMap_Tone_Ramp(U, Base, Bands): a value U uniform on [0, 1] mapped to Base^((Bands + 1)(1 - U)),
// so that `threshold Base threshold_base Base threshold_bands Bands` inks where
// U < 1 - (k + 1) / (Bands + 1), k the band of I: a coverage of 1 - (k + 1) / (Bands + 1).
#declare QMap_Tone_Ramp = function(U, Base, Bands) { pow(Base, (Bands + 1) * (1 - U)) }

// ============================================================================================
// 24. Line engraving: the engraving screen thresholded by the tone (a dither function), so
//     the lines swell where the surface is dark and thin out to hairlines in the light.
// ============================================================================================
// Usage: QMap_Line_Engraving(Ink, Paper, Scale)
//    Ink, Paper  colours of the lines and of the paper
//    Scale       distance between the lines, world units, > 0
#macro QMap_Line_Engraving(Ink, Paper, Scale)
   QMap_Styles_Check_Scale("QMap_Line_Engraving", Scale)
   finish {
      ambient 0.1 diffuse 0.85
      qmap {
         scale Scale
         rotate <0, 0, 18>
         pattern {
            #if (QMap_Style_Tone)  // uniform on [0, 1]: the tone solve sets its threshold
               function { QMap_Engraving_Screen(x, y, z) }
            #else
               function { QMap_Tone_Ramp(QMap_Engraving_Screen(x, y, z), 0.75, 8) }
               threshold 0.75 threshold_base 0.75 threshold_bands 8
            #end
         }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color Paper  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Line_Engraving = QMap_Line_Engraving(rgb <0.08, 0.05, 0.12>, rgb <0.97, 0.95, 0.9>, 0.05)

// ============================================================================================
// 25. Tonal art map: hand-drawn-looking strokes from the stroke texture qmap_strokes.png
//     (made by scripts/gen-stroke-texture.py), a threshold image whose darker tones add
//     strokes to those of the lighter ones: hatching, then cross-hatching, then a third
//     direction (Winkenbach and Salesin 1994; Praun et al. 2001). It is tiled in Q-map
//     space, in the x-y plane.
// ============================================================================================
// Usage: QMap_Tonal_Art_Map(Ink, Scale)
//    Ink         colour of the strokes
//    Scale       size of one tile of the stroke image, world units, > 0 (2.5: strokes about
//                0.02 units wide and 0.2 - 0.75 long)
#declare QMap_Strokes_Fn = function { pattern { image_pattern { png "qmap_strokes.png" } } }
#macro QMap_Tonal_Art_Map(Ink, Scale)
   QMap_Styles_Check_Scale("QMap_Tonal_Art_Map", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         pattern {
            #if (QMap_Style_Tone)  // uniform on [0, 1]: the tone solve sets its threshold
               function { QMap_Strokes_Fn(x, y, z) }
            #else
               function { QMap_Tone_Ramp(QMap_Strokes_Fn(x, y, z), 0.7, 6) }
               threshold 0.7 threshold_base 0.7 threshold_bands 6
            #end
         }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Tonal_Art_Map = QMap_Tonal_Art_Map(rgb <0.1, 0.08, 0.06>, 2.5)

// ============================================================================================
// 26. Crackle stipple: dots around the random feature points of a crackle pattern (form
//     <1, 0, 0>: the distance to the nearest point), roughened by turbulence; darker tones
//     give larger dots, which merge in the shadows.
// ============================================================================================
// Usage: QMap_Crackle_Stipple(Ink, Scale)
//    Ink         colour of the dots
//    Scale       distance between the dots, world units, > 0
#macro QMap_Crackle_Stipple(Ink, Scale)
   QMap_Styles_Check_Scale("QMap_Crackle_Stipple", Scale)
   finish {
      ambient 0.1 diffuse 0.8
      qmap {
         scale Scale
         pattern {
            crackle form <1, 0, 0> turbulence 0.15
            threshold 0.95 threshold_base 0.82 threshold_bands 6
         }
         tone_gamma QMap_Style_Tone_Gamma tone QMap_Style_Tone
         in  { color Ink    operators QM_A_ALONE, QM_A_ALONE }
         out { color rgb 1  operators QM_A_ALONE, QM_A_ALONE }
      }
   }
#end
#declare QMap_F_Crackle_Stipple = QMap_Crackle_Stipple(rgb 0, 0.05)

// ============================================================================================
// Line styles: feature lines drawn by the ray tracer (docs/qmap-reference.md section 14),
// for any object. Each macro expands to a `lines { }` block, to be written inside a finish,
// alone or after a style:
//
//     sphere { 0, 1 pigment { rgb 1 } finish { QMap_F_Cross_Hatch QMap_Lines_Ink() } }
//     box { -1, 1 finish { diffuse 0.8 QMap_Lines(0.006, 0.002, rgb <0.3, 0.1, 0>) } }
//
// Widths are fractions of the image width (0.004 is 1.6 pixels at 400 wide), so a drawing
// keeps its lines at every resolution.
// ============================================================================================
#macro QMap_Styles_Check_Line_Width(Macro_Name, Param_Name, Value)
   #if (Value < 0 | Value > 0.1)
      #error concat(Macro_Name, ": ", Param_Name, " must be in 0..0.1 (a fraction of the image width), got ",
                    QMap_Str(Value), "\n")
   #end
#end

// Profile, inner and boundary lines in one ink.
// Usage: QMap_Lines(Profile_Width, Inner_Width, Ink)
//    Profile_Width  the silhouette's width, 0..0.1 of the image width
//    Inner_Width    the width of creases and of boundaries between objects, 0..0.1
//    Ink            the lines' colour
#macro QMap_Lines(Profile_Width, Inner_Width, Ink)
   QMap_Styles_Check_Line_Width("QMap_Lines", "Profile_Width", Profile_Width)
   QMap_Styles_Check_Line_Width("QMap_Lines", "Inner_Width", Inner_Width)
   lines {
      profile  { width Profile_Width color Ink }
      inner    { width Inner_Width color Ink }
      boundary { width Inner_Width color Ink }
   }
#end

// Black ink, the profile twice as heavy as the creases, as on the paper's crate.
// Usage: QMap_Lines_Ink()
#macro QMap_Lines_Ink() QMap_Lines(0.004, 0.002, rgb 0) #end

// A bold outline and light creases, for small objects or a poster look.
// Usage: QMap_Lines_Heavy()
#macro QMap_Lines_Heavy() QMap_Lines(0.009, 0.0025, rgb 0) #end

// Lines that thicken in shadow, as illustrators draw them (Eq. 9 for lines: the width is
// Width * 1.7^-k over three bands of the light, so the darkest third draws Width).
// Usage: QMap_Lines_Shadow(Width, Ink)
//    Width   the profile's width in the darkest band, 0..0.1 (creases: half of it)
//    Ink     the lines' colour
#macro QMap_Lines_Shadow(Width, Ink)
   QMap_Styles_Check_Line_Width("QMap_Lines_Shadow", "Width", Width)
   lines {
      profile  { width Width width_base 1.7 width_bands 3 color Ink }
      inner    { width Width / 2 width_base 1.7 width_bands 3 color Ink }
      boundary { width Width / 2 width_base 1.7 width_bands 3 color Ink }
   }
#end

// Dashed lines ("edges too can be Q-mapped"): the lines are drawn where a Q-map of slabs
// across y is in, so the dashes stay on the object as it moves.
// Usage: QMap_Lines_Dashed(Dash, Ink)
//    Dash    the dash period in object units, > 0 (dashes fill half of it)
//    Ink     the lines' colour
#macro QMap_Lines_Dashed(Dash, Ink)
   QMap_Styles_Check_Scale("QMap_Lines_Dashed", Dash)
   lines {
      profile { width 0.005 color Ink }
      inner   { width 0.003 color Ink }
      boundary off
      qmap { slab_set { normal y } gap Dash width Dash / 2 width_adjust off marks { "01" } filter off }
   }
#end

// --------------------------------------------------------------------------------------------
// The list of every style, for galleries and loops: QMap_Styles_Count finishes in
// QMap_Styles[] and their display names in QMap_Style_Names[], in the order above. Both
// arrays, and the count, come from the one list in QMap_Styles_List() below, one
// QMap_Styles_Entry(Name, QMap_F_<Name>) a style, so they cannot drift apart; a new style is
// one line here. ctest docs.styles_index checks that the list names every QMap_F_ identifier
// declared above, in their order, each with its own name, and every style of docs/styles.md.
// --------------------------------------------------------------------------------------------
#macro QMap_Styles_List()
   QMap_Styles_Entry("Photoreal",       QMap_F_Photoreal)
   QMap_Styles_Entry("Cross_Hatch",     QMap_F_Cross_Hatch)
   QMap_Styles_Entry("Parallel_Hatch",  QMap_F_Parallel_Hatch)
   QMap_Styles_Entry("Half_Tone",       QMap_F_Half_Tone)
   QMap_Styles_Entry("Pen_And_Ink",     QMap_F_Pen_And_Ink)
   QMap_Styles_Entry("Ink_Wash",        QMap_F_Ink_Wash)
   QMap_Styles_Entry("Pastel",          QMap_F_Pastel)
   QMap_Styles_Entry("Copperplate",     QMap_F_Copperplate)
   QMap_Styles_Entry("Scribble",        QMap_F_Scribble)
   QMap_Styles_Entry("Stipple",         QMap_F_Stipple)
   QMap_Styles_Entry("Wood",            QMap_F_Wood)
   QMap_Styles_Entry("Marble",          QMap_F_Marble)
   QMap_Styles_Entry("Fur",             QMap_F_Fur)
   QMap_Styles_Entry("Toon",            QMap_F_Toon)
   QMap_Styles_Entry("Highlight",       QMap_F_Highlight)
   QMap_Styles_Entry("Reversed_Shadow", QMap_F_Reversed_Shadow)
   QMap_Styles_Entry("Tinted_Shadow",   QMap_F_Tinted_Shadow)
   QMap_Styles_Entry("Cut_Away",        QMap_F_Cut_Away)
   QMap_Styles_Entry("Sci_Vis",         QMap_F_Sci_Vis)
   QMap_Styles_Entry("Pop_Art",         QMap_F_Pop_Art)
   QMap_Styles_Entry("Weave",           QMap_F_Weave)
   QMap_Styles_Entry("Blueprint",       QMap_F_Blueprint)
   QMap_Styles_Entry("Charcoal",        QMap_F_Charcoal)
   QMap_Styles_Entry("Line_Engraving",  QMap_F_Line_Engraving)
   QMap_Styles_Entry("Tonal_Art_Map",   QMap_F_Tonal_Art_Map)
   QMap_Styles_Entry("Crackle_Stipple", QMap_F_Crackle_Stipple)
#end
// QMap_Styles_Entry (internal): the list's first pass only counts, the second fills the arrays.
#macro QMap_Styles_Entry(Name, Finish)
   #ifdef (QMap_Style_Names)
      #declare QMap_Style_Names[QMap_Styles_Count] = Name;
      #declare QMap_Styles[QMap_Styles_Count] = Finish;
   #end
   #declare QMap_Styles_Count = QMap_Styles_Count + 1;
#end
#declare QMap_Styles_Count = 0;
QMap_Styles_List()
#declare QMap_Styles = array[QMap_Styles_Count];
#declare QMap_Style_Names = array[QMap_Styles_Count];
#declare QMap_Styles_Count = 0;
QMap_Styles_List()

// --------------------------------------------------------------------------------------------
// Deprecated names, kept so older scenes keep working; they give the same Q-maps. They are
// not styles of their own: not in QMap_Styles[], and indented, since tests/scenes takes each
// `#declare QMap_F_` at the start of a line for a style (qmap-video's --style, which accepts
// indented ones too, still takes QMap_F_Hatch).
//    QMap_F_Hatch      -> QMap_F_Parallel_Hatch  (parallel lines; cross-hatching is
//                         QMap_F_Cross_Hatch; an identifier cannot warn)
//    QMap_Hatch_Lines  -> QMap_Parallel_Hatch    (warns the first time it is used)
//    QMap_Engraving    -> QMap_Copperplate       (the macro of QMap_F_Copperplate; warns the
//                         first time it is used)
// --------------------------------------------------------------------------------------------
   #declare QMap_F_Hatch = QMap_F_Parallel_Hatch;

#macro QMap_Hatch_Lines(Width, Ink, Scale)
   #ifndef (QMap_Styles_Warned_Hatch_Lines)  // once per parse, not once per object
      #declare QMap_Styles_Warned_Hatch_Lines = true;
      #warning "QMap_Hatch_Lines is deprecated: use QMap_Parallel_Hatch, the same style\n"
   #end
   QMap_Styles_Check_Unit("QMap_Hatch_Lines", "Width", Width)
   QMap_Styles_Check_Scale("QMap_Hatch_Lines", Scale)
   QMap_Parallel_Hatch(Width, Ink, Scale)
#end

#macro QMap_Engraving(Ink, Paper, Scale)
   #ifndef (QMap_Styles_Warned_Engraving)  // once per parse, not once per object
      #declare QMap_Styles_Warned_Engraving = true;
      #warning "QMap_Engraving is deprecated: use QMap_Copperplate, the same style\n"
   #end
   QMap_Styles_Check_Scale("QMap_Engraving", Scale)
   QMap_Copperplate(Ink, Paper, Scale)
#end

#version QMap_Styles_Inc_Temp;
#end
