// The contact sheet of qmap_styles.inc: every style on the reference sphere (radius 1,
// orange pigment, key light from the upper left, grey checkered backdrop that shows
// through cut-aways), labelled with its identifier QMap_F_<Name>. The styles come from
// the arrays QMap_Styles[] / QMap_Style_Names[] of qmap_styles.inc, so a new style shows
// up here once it is added there. The last row shows the line styles QMap_Lines_*() on a
// notched sphere (its cut has creases), each over a plain white finish.
// Produces docs/images/contact_sheet.png:
//   cd scenes/gallery && povray-qmap +Icontact_sheet.pov +O../../docs/images/contact_sheet.png \
//       +W800 +H880 -A
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/gallery/contact_sheet.pov +Ocontact_sheet.png +W800 +H880 -A
// (filtered marks need no anti-aliasing)
#version 3.7;
#include "qmap_styles.inc"

global_settings { assumed_gamma 1.0 }

#declare Columns = 6;
#declare Style_Rows = ceil(QMap_Styles_Count / Columns);
#declare Rows = Style_Rows + 1;                      // and a row of line styles
#declare Cell = 2.6;                                 // cell pitch (sphere radius 1)

camera { orthographic location <0, 0, -20> look_at 0
         right x * Columns * Cell up y * Rows * (Cell + 0.25) }
light_source { <-18, 21, -24> color rgb 0.9 }        // as in tests/scenes/style_sphere.inc
light_source { <24, -6, -18> color rgb 0.2 shadowless }
background { color rgb 1 }
plane { z, 2.5
   pigment { checker color rgb 0.75 color rgb 0.9 scale 0.5 }
   finish { ambient 0.6 diffuse 0.4 }
}

#declare I = 0;
#while (I < QMap_Styles_Count)
   #declare Col = mod(I, Columns);
   #declare Row = div(I, Columns);
   #declare Centre = <(Col - (Columns - 1) / 2) * Cell,
                      ((Rows - 1) / 2 - Row) * (Cell + 0.25) + 0.2, 0>;
   sphere { Centre, 1
      pigment { color rgb <0.95, 0.55, 0.3> }
      finish { QMap_Styles[I] }
      no_shadow
   }
   #declare Label = text { ttf "cyrvetic.ttf" QMap_Style_Names[I] 0.05, 0 }
   #declare Label_Width = max_extent(Label).x - min_extent(Label).x;
   object { Label scale 0.3 translate Centre + <-0.15 * Label_Width, -1.38, -1.2>
      pigment { color rgb 0 } finish { ambient 1 diffuse 0 } no_shadow }
   #declare I = I + 1;
#end

// Line styles, on a sphere notched by a box.
#declare Line_Style_Names = array[4] { "Lines_Ink", "Lines_Heavy", "Lines_Shadow", "Lines_Dashed" }
#declare I = 0;
#while (I < 4)
   #declare Centre = <(I - (Columns - 1) / 2) * Cell, ((Rows - 1) / 2 - Style_Rows) * (Cell + 0.25) + 0.2, 0>;
   difference {
      sphere { 0, 1 }
      box { <0, 0, -2>, <2, 2, 0> rotate <0, -30, 0> }
      translate Centre
      pigment { color rgb 1 }
      finish { ambient 0.25 diffuse 0.75
         #switch (I)
            #case (0) QMap_Lines_Ink() #break
            #case (1) QMap_Lines_Heavy() #break
            #case (2) QMap_Lines_Shadow(0.006, rgb 0) #break
            #case (3) QMap_Lines_Dashed(0.15, rgb <0.6, 0, 0>) #break
         #end
      }
      no_shadow
   }
   #declare Label = text { ttf "cyrvetic.ttf" Line_Style_Names[I] 0.05, 0 }
   #declare Label_Width = max_extent(Label).x - min_extent(Label).x;
   object { Label scale 0.3 translate Centre + <-0.15 * Label_Width, -1.38, -1.2>
      pigment { color rgb 0 } finish { ambient 1 diffuse 0 } no_shadow }
   #declare I = I + 1;
#end
