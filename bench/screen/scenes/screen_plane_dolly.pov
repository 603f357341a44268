// File: bench/screen/scenes/screen_plane_dolly.pov
// Description: bench/aa's flicker case (bench/aa/scenes/receding_plane.pov and its dolly:
//   the ground plane cross-hatched with lines along x and z, gap 0.05 width 0.015, the
//   horizon on row H/3, the camera moving 0.24 a frame along z), with screen_gap as an
//   option, for bench/screen.sh's flicker measure over bench/aa.sh's static region (the
//   rows just below the horizon).
// Usage: povray-qmap +Ibench/screen/scenes/screen_plane_dolly.pov Declare=QMS=1 +KFI1 +KFF16 +W640 +H480
//   Declare=QMS=0|1   screen_gap off or 0.02 [1]
//   Declare=QMSF=0|1  screen_foreshortening off or on [1, the option's default]: on, the lines
//                     along x crowd toward the horizon and become their tone where they come
//                     closer than a few pixels, so the static region stays still; off, they
//                     keep the target spacing up to the horizon, and move with the plane
//   Declare=Sets=1|2  1: only the lines along z (the slab set of normal x), whose image does
//                     not change in the dolly; 2: the cross-hatch [2]
//   Declare=Ink=0|1   1: black lines on white paper, ambient 1 (for linear output,
//                     File_Gamma=1.0, a pixel's ink is 1 - its value) [0]
//   Declare=Swim=0|1  1: the swimming control of the no-swimming measure
//                     (tests/render/screen_test.cpp): the Q-map moves with the camera along z
//                     and as far along x, so that the lines across the view keep their places
//                     on the image and the lines along it slide sideways over the plane [0]
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (QMS) #declare QMS = 1; #end
#ifndef (QMSF) #declare QMSF = 1; #end
#ifndef (Sets) #declare Sets = 2; #end
#ifndef (Ink) #declare Ink = 0; #end
#ifndef (Swim) #declare Swim = 0; #end
#declare Camera_Z = 0.24 * max(frame_number - 1, 0);

#declare Aspect = image_width / image_height;
#declare Tan_Half_V = tan(radians(30)) / Aspect;
#declare Tilt = atan(Tan_Half_V / 3);
camera {
  perspective
  location  <0, 1, Camera_Z>
  direction <0, -sin(Tilt), cos(Tilt)> / (2 * Tan_Half_V)
  up        <0, cos(Tilt), sin(Tilt)>
  right     x * Aspect
}
light_source { <0.3, 1, -0.5> * 1000 color rgb 1 parallel point_at <0, 0, 0> }
background { color rgb <0.78, 0.86, 1> }

plane { y, 0
  pigment { color rgb 1 }
  finish {
    #if (Ink) ambient 1 diffuse 0 #else ambient 0.15 diffuse 0.75 #end
    qmap {
      slab_set { normal x gap 0.05 width 0.015 }
      #if (Sets = 2)
        slab_set { normal z gap 0.05 width 0.015 }
        marks { "0111" }
      #else
        marks { "01" }
      #end
      #if (Ink)
        in  { color rgb 0 }
        out { color rgb 1 }
      #else
        in  { color rgb <0.08, 0.07, 0.06> }
        out { color rgb <1, 0.99, 0.96> }
      #end
      filter on
      #if (Swim) translate <1, 0, 1> * Camera_Z #end
      #if (QMS) screen_gap 0.02 screen_foreshortening QMSF #end
    }
  }
}
