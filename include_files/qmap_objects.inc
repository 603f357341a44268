// This work is licensed under the Creative Commons Attribution-ShareAlike 3.0 Unported License.
// To view a copy of this license, visit http://creativecommons.org/licenses/by-sa/3.0/ or send a
// letter to Creative Commons, 444 Castro Street, Suite 900, Mountain View, California, 94041, USA.

//    Persistence of Vision Ray Tracer version 3.7 Include File (povray-qmap)
//    File: qmap_objects.inc
//    Last updated: 2026.12.17
//    Description: CSG models of the objects in the scenes of P. Hall, "Nonphotorealistic
//                 Rendering by Q-mapping", CGF 18(1), 1999 (still life of Figs. 7, 10, 11,
//                 13, 14): bottle, crate, table, ball, snowman with hat, wall, boat.
//
//    Usage: #include "qmap_objects.inc", then place an identifier with its own texture:
//
//        object { QMap_Obj_Bottle
//           pigment { rgb <0.3, 0.6, 0.35> } finish { QMap_F_Parallel_Hatch }
//        }
//
//    The identifiers carry geometry only (no texture), so any style of qmap_styles.inc
//    can be put on them; QMap_Snowman() is a macro because its hat takes a second texture.
//    Units: one unit is about 25 cm of the paper's still life. Every object stands on the
//    plane y = 0 (its base centred on the y axis) unless said otherwise; sizes are below.

#ifndef(QMap_Objects_Inc_Temp)
#declare QMap_Objects_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
   #debug "including qmap_objects.inc\n"
#end

// --------------------------------------------------------------------------------------------
// Bottle: a wine bottle, radius 0.45, height 2.2 (body 0 - 1.2, shoulder, neck 0.14 to 2.1,
// lip torus at 2.1). A closed solid (usable with transparent pigments and interiors).
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Bottle =
   merge {
      cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.45 }
      sphere   { <0, 1.2, 0>, 0.45 scale <1, 0.7, 1> translate <0, 0.36, 0> }
      cone     { <0, 1.45, 0>, 0.3, <0, 1.75, 0>, 0.14 }
      cylinder { <0, 1.7, 0>, <0, 2.1, 0>, 0.14 }
      torus    { 0.14, 0.04 translate <0, 2.1, 0> }
   }

// --------------------------------------------------------------------------------------------
// Crate: a wooden crate, 1.2 x 0.9 x 0.9 (x from -0.6 to 0.6, y 0 - 0.9, z -0.45 to 0.45),
// three horizontal planks per side separated by grooves 0.02 deep, and corner posts
// 0.12 square that stand 0.02 proud of the sides and top (height 0.92).
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Crate =
   union {
      difference {
         box { <-0.6, 0, -0.45>, <0.6, 0.9, 0.45> }
         box { <-0.7, 0.288, -0.55>, <0.7, 0.312, 0.55> }     // groove between planks 1, 2
         box { <-0.7, 0.588, -0.55>, <0.7, 0.612, 0.55> }     // groove between planks 2, 3
      }
      box { <-0.58, 0, -0.43>, <0.58, 0.9, 0.43> }             // groove bottoms, 0.02 deep
      #local QMap_Obj_I = 0;
      #while (QMap_Obj_I < 4)                                  // corner posts, 0.12 square
         box { <-0.06, 0, -0.06>, <0.06, 0.92, 0.06>
               translate <(mod(QMap_Obj_I, 2) * 2 - 1) * 0.56, 0,
                          (div(QMap_Obj_I, 2) * 2 - 1) * 0.41> }
         #local QMap_Obj_I = QMap_Obj_I + 1;
      #end
   }
#undef QMap_Obj_I

// --------------------------------------------------------------------------------------------
// Table: a top 6 x 0.12 x 3 (x -3 .. 3, z -1.5 .. 1.5) whose upper face is at y = 0, on four
// legs 0.16 square reaching down to y = -2.2; objects placed on y = 0 stand on it.
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Table =
   union {
      box { <-3, -0.12, -1.5>, <3, 0, 1.5> }
      box { <-2.85, -2.2, -1.35>, <-2.69, -0.12, -1.19> }
      box { < 2.69, -2.2, -1.35>, < 2.85, -0.12, -1.19> }
      box { <-2.85, -2.2,  1.19>, <-2.69, -0.12,  1.35> }
      box { < 2.69, -2.2,  1.19>, < 2.85, -0.12,  1.35> }
   }

// --------------------------------------------------------------------------------------------
// Ball: a ball of radius 0.35 resting on y = 0 (centre <0, 0.35, 0>).
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Ball = sphere { <0, 0.35, 0>, 0.35 }

// --------------------------------------------------------------------------------------------
// Wall: a wall 8 wide, 5 high, 0.2 thick, its front face the plane z = 0 (x -4 .. 4,
// y 0 .. 5, z 0 .. 0.2); translate it to stand behind a scene.
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Wall = box { <-4, 0, 0>, <4, 5, 0.2> }

// --------------------------------------------------------------------------------------------
// Snowman body (Fig. 10): three spheres, radii 0.6, 0.42, 0.3, total height 2.25 (the top
// of the head at y = 2.25), nose and buttons included; width 1.2.
// Snowman hat: a top hat, brim radius 0.36 at y = 2.13, crown radius 0.22 up to y = 2.6;
// it sits on QMap_Obj_Snowman_Body.
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Snowman_Body =
   union {
      sphere { <0, 0.55, 0>, 0.6 }
      sphere { <0, 1.38, 0>, 0.42 }
      sphere { <0, 1.97, 0>, 0.3 }
      cone   { <0, 1.97, -0.27>, 0.05, <0, 1.95, -0.5>, 0 }          // nose
      sphere { <0, 1.4, -0.41>, 0.04 }                                // buttons
      sphere { <0, 1.2, -0.37>, 0.04 }
      sphere { <0, 1.58, -0.37>, 0.04 }
   }
#declare QMap_Obj_Snowman_Hat =
   union {
      cylinder { <0, 2.13, 0>, <0, 2.17, 0>, 0.36 }
      cylinder { <0, 2.13, 0>, <0, 2.6, 0>, 0.22 }
      rotate <0, 0, -8> translate <0.03, 0, 0>
   }

// Usage: QMap_Snowman(Body_Texture, Hat_Texture)
//    Body_Texture   texture of the three snowballs (e.g. white, with a Q-map finish)
//    Hat_Texture    texture of the hat (darker: it supports fewer intensity regions)
// Returns a union standing on y = 0, 1.2 wide and 2.6 high.
#macro QMap_Snowman(Body_Texture, Hat_Texture)
   union {
      object { QMap_Obj_Snowman_Body texture { Body_Texture } }
      object { QMap_Obj_Snowman_Hat  texture { Hat_Texture } }
   }
#end

// --------------------------------------------------------------------------------------------
// Boat (Fig. 3, the cartoon): a hull 2.4 long (x -1.2 .. 1.2), 0.8 wide, its deck at y = 0.5
// and its keel at y = 0 (sink it a little into the sea), a mast 1.8 high at x = 0.
// QMap_Obj_Sail is its sail, a thin triangle-ish prism beside the mast.
// --------------------------------------------------------------------------------------------
#declare QMap_Obj_Boat =
   union {
      intersection {
         cylinder { <-1.3, 1.4, 0>, <1.3, 1.4, 0>, 1.4 scale <1, 1, 0.3> }
         box { <-1.2, 0, -0.5>, <1.2, 0.5, 0.5> }
         sphere { 0, 1.35 scale <1, 0.8, 0.5> translate <0, 0.6, 0> }
      }
      cylinder { <0, 0.5, 0>, <0, 2.3, 0>, 0.04 }
   }
#declare QMap_Obj_Sail =
   prism { linear_sweep linear_spline -0.02, 0.02, 4, <0.08, 0.65>, <1.0, 0.65>, <0.08, 2.2>, <0.08, 0.65>
           rotate <-90, 0, 0> }

#version QMap_Objects_Inc_Temp;
#end
