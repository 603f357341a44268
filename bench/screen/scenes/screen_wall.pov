// File: bench/screen/scenes/screen_wall.pov
// Description: the screen-stable marks benchmark (bench/screen.sh): a wall x = 1 receding
//   from the camera, hatched with vertical lines (one slab set, normal z, gap 0.05, width
//   0.015), seen by a camera at <Camera_X, 0, Camera_Z> looking along z, 60 degrees across, yawed
//   so that the vanishing point lies on column W/6. The wall fills the image right of it,
//   from 0.88 units away at the right edge to about 26 units 20 columns right of the
//   vanishing point at 640 pixels across: more than 20x in depth. One image column is one
//   depth, and the lines are vertical, so each band of columns has one line spacing, from
//   the row spectrum. The in and out colours are black and white and the output is linear
//   (File_Gamma=1.0), so a pixel's ink is 1 - its value.
// Usage: povray-qmap +Ibench/screen/scenes/screen_wall.pov Declare=QMS=1 +W640 +H240 File_Gamma=1.0
//   Declare=QMS=0|1   screen_gap off or 0.02 [1]
//   Declare=QMF=0|1   filter off or on [1]
//   Declare=QMSF=0|1  screen_foreshortening off or on [0]: off, the lines across the wall's
//                     slant keep the target spacing (qmap-reference.md section 5.9); on (the
//                     option's default), the slant crowds them toward the far end
//   Camera_X          the camera's position along x, toward the wall (the dolly: +KFI1 +KFF16
//                     moves it 0.04 a frame, from 1 unit away to 0.4)
//   Camera_Z          its position along z [0]
//   Declare=Swim=0|1  1: the swimming control of the no-swimming measure (bench/screen.py,
//                     tests/render/screen_test.cpp): the Q-map scaled along z by the camera's
//                     distance to the wall, 1 - Camera_X, so that the lines keep their places
//                     on the image and slide over the wall as the camera approaches [0]
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (QMS) #declare QMS = 1; #end
#ifndef (QMF) #declare QMF = 1; #end
#ifndef (QMSF) #declare QMSF = 0; #end
#ifndef (Camera_X) #declare Camera_X = 0.04 * max(frame_number - 1, 0); #end
#ifndef (Camera_Z) #declare Camera_Z = 0; #end
#ifndef (Swim) #declare Swim = 0; #end

#declare Aspect = image_width / image_height;
#declare Tan_Half_H = tan(radians(30));
#declare Yaw = atan(2 * Tan_Half_H / 3);
camera {
  perspective
  location  <Camera_X, 0, Camera_Z>
  direction <sin(Yaw), 0, cos(Yaw)> * Aspect / (2 * Tan_Half_H)
  up        y
  right     <cos(Yaw), 0, -sin(Yaw)> * Aspect
}
background { color rgb <0.5, 0.5, 0.5> }

plane { x, 1
  pigment { color rgb 1 }
  finish {
    ambient 1 diffuse 0
    qmap {
      slab_set { normal z gap 0.05 width 0.015 }
      marks { "01" }
      in  { color rgb 0 }
      out { color rgb 1 }
      filter QMF
      #if (Swim) scale <1, 1, 1 - Camera_X> #end
      #if (QMS) screen_gap 0.02 screen_foreshortening QMSF #end
    }
  }
}
