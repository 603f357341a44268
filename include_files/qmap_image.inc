// This work is licensed under the Creative Commons Attribution-ShareAlike 3.0 Unported License.
// To view a copy of this license, visit http://creativecommons.org/licenses/by-sa/3.0/ or send a
// letter to Creative Commons, 444 Castro Street, Suite 900, Mountain View, California, 94041, USA.

//    Persistence of Vision Ray Tracer version 3.7 Include File (povray-qmap)
//    File: qmap_image.inc
//    Last updated: 2026.12.17
//    Description: Q-mapping a picture or a video frame (the video of Fig. 14 of P. Hall,
//                 "Nonphotorealistic Rendering by Q-mapping", CGF 18(1), 1999): a camera,
//                 global_settings and a flat object that show an image file drawn in a style.
//                 Used by tools/qmap-video.
//
//    Usage: #include "qmap_image.inc" (and "qmap_styles.inc" for the styles), then call
//    QMap_Image(File, Finish) for a still or QMap_Image_Frame(File, Finish, Frame,
//    Time_Scale, Mark_Scale) for a frame of a clip; either can be a whole scene file:
//
//        #include "qmap_styles.inc"
//        #include "qmap_image.inc"
//        QMap_Image("photo.png", QMap_F_Cross_Hatch)
//
//        povray-qmap scene.pov +W640 +H480 File_Gamma=1.0
//
//    qmap.inc includes this file too, so scenes written when these macros lived in qmap.inc
//    keep working; new scenes include qmap_image.inc themselves.
//
//    The picture is shown as a flat, unlit surface (emission 1, ambient 0, diffuse 0, no
//    specular, no reflection; the style's other finish items and its whole Q-map stack are
//    kept), so L = D = the image's colour, and the intensity I that adapts the marks is
//    max(r, g, b) of the pixel as stored in the file (read with gamma 1.0; render with
//    File_Gamma=1.0 to write colours back unchanged, as qmap-video does). An orthographic
//    camera covers the whole render; the picture keeps its own aspect ratio (max_extent of
//    its image_map) and is centred, the rest of the frame showing the background.
//
//    Coordinates (before the style's own transforms): output pixel (x, y), x to the right
//    and y down from the render's top-left corner, one unit per output pixel, of frame Frame
//    is the point (x, y, Frame * Time_Scale). The style is then scaled by Mark_Scale, i.e.
//    one unit of the style (tuned for objects about 1 unit across, marks 0.04 - 0.12 apart)
//    spans Mark_Scale pixels. Marks are therefore fixed in (x, y, t): with Time_Scale 0 (the
//    default of QMap_Image) a pixel whose colour does not change keeps exactly the same marks
//    in every frame; with Time_Scale > 0 styles whose texture varies along z (squiggle,
//    fracture, noise, slab normals with a z component, width_adjust off) evolve slowly in
//    time, and styles that do not (e.g. QMap_F_Cross_Hatch, QMap_F_Half_Tone) are
//    unaffected. QMap_Image and QMap_Image_Frame emit `global_settings { assumed_gamma 1.0 }`,
//    a camera and the object.

#ifndef(QMap_Image_Inc_Temp)
#declare QMap_Image_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
   #debug "including qmap_image.inc\n"
#end

// A number as a scene writes it, for messages: the shortest fixed-point string that reads
// back as the same value (QMap_Str(-0.01) is "-0.01", QMap_Str(200) is "200", where
// QMap_Str(V) gives "-0.010000" and "200.000000"): the fewest decimals, 0 to 40, for which
// val(str(V, 0, P)) is exactly V (compared with < and >: POV-Ray's = and != allow 1e-10).
// qmap.inc and qmap_styles.inc use it too (qmap.inc includes this file).
// Usage: QMap_Str(V), a string.
#macro QMap_Str(V)
   #local QMap_Str_P = 0;
   #local QMap_Str_S = str(V, 0, 0);
   #while (QMap_Str_P < 40 & (val(QMap_Str_S) < V | val(QMap_Str_S) > V))
      #local QMap_Str_P = QMap_Str_P + 1;
      #local QMap_Str_S = str(V, 0, QMap_Str_P);
   #end
   QMap_Str_S
#end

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
      #error concat("QMap_Image_Frame: Frame must be >= 0, got ", QMap_Str(Frame), "\n")
   #end
   #if (Time_Scale < 0)
      #error concat("QMap_Image_Frame: Time_Scale must be >= 0, got ",
                    QMap_Str(Time_Scale), "\n")
   #end
   #if (Mark_Scale <= 0)
      #error concat("QMap_Image_Frame: Mark_Scale must be > 0, got ",
                    QMap_Str(Mark_Scale), "\n")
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

#version QMap_Image_Inc_Temp;
#end
