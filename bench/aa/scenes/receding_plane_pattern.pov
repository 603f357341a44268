// File: bench/aa/scenes/receding_plane_pattern.pov
// Description: the moire case of the anti-aliasing benchmark (receding_plane.pov: the same
//   plane, camera and light) drawn with a binary texture from a pattern
//   (docs/qmap-reference.md, section 15): the stroke texture of QMap_Tonal_Art_Map,
//   qmap_strokes.png, tiled every 2.5 units in the ground plane (strokes about 0.016 units
//   wide), at one tone. Towards the horizon the strokes fall below a pixel. For
//   bench/aa_pattern.py.
// Usage: povray-qmap +Ibench/aa/scenes/receding_plane_pattern.pov +Lbench/aa/scenes Declare=QMF=1
//   Declare=QMF=0|1   filter off or on (aa_filter.inc) [1]
//   Declare=Camera_Z=Z  the camera's z (the dolly) [0]
#version 3.7;
#include "qmap_styles.inc"
#include "aa_filter.inc"
global_settings { assumed_gamma 1.0 }

#ifndef (Camera_Z) #declare Camera_Z = 0; #end

#declare Aspect = image_width / image_height;
#declare Tan_Half_V = tan(radians(30)) / Aspect;      // vertical half field of view
#declare Tilt = atan(Tan_Half_V / 3);                 // horizon at 1/6 of the height above the centre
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
    ambient 0.15 diffuse 0.75
    qmap {
      rotate x * 90 scale 2.5                     // the stroke image in the ground plane
      pattern { function { QMap_Tone_Ramp(QMap_Strokes_Fn(x, y, z), 0.7, 6) }
                threshold 0.7 threshold_base 0.7 threshold_bands 6 }
      in  { color rgb <0.08, 0.07, 0.06> }
      out { color rgb <1, 0.99, 0.96> }
      AA_Filter()
    }
  }
}
