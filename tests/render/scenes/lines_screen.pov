// File: tests/render/scenes/lines_screen.pov
// Description: Q-mapped lines with screen-stable dashes (tests/render/lines_test.cpp,
//   LinesScreenGap.*). A block's top edge recedes from 0.9 to about 26 units away, as the wall
//   of bench/screen/scenes/screen_wall.pov does (the same camera): its profile line, drawn
//   below the edge, is dashed by the line style's Q-map (slabs across the edge, gap 0.1)
//   with screen_gap 0.03 and screen_foreshortening off, so the dashes keep about 0.03 of the
//   image width apart from far to near (on, the edge's slant would crowd them toward the far
//   end, as a receding dashed line is drawn in perspective). The background is grey (0.5), the block white, the line black; output linear.
// Usage: povray-qmap +Itests/render/scenes/lines_screen.pov +W640 +H160 File_Gamma=1.0
//   Declare=QMS=0|1   the line style's screen_gap off or 0.03 [1]
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (QMS) #declare QMS = 1; #end

#declare Aspect = image_width / image_height;
#declare Tan_Half_H = tan(radians(30));
#declare Yaw = atan(2 * Tan_Half_H / 3);
camera {
  perspective
  location  <0, 0, 0>
  direction <sin(Yaw), 0, cos(Yaw)> * Aspect / (2 * Tan_Half_H)
  up        y
  right     <cos(Yaw), 0, -sin(Yaw)> * Aspect
}
background { color rgb 0.5 }

box { <1, -10, -1>, <3, 0.1, 200>
  pigment { color rgb 1 }
  finish {
    ambient 1 diffuse 0
    lines {
      profile { width 0.01 } inner off boundary off
      qmap {
        slab_set { normal z gap 0.1 width 0.05 }
        width_adjust off marks { "01" } filter off
        #if (QMS) screen_gap 0.03 screen_foreshortening off #end
      }
    }
  }
}
