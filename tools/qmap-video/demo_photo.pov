// The "photograph" of the qmap-video demo (docs/images/video_before.png), rendered by
// stock POV-Ray:  povray -D +A0.2 +W320 +H240 demo_photo.pov +Ovideo_before.png
// then:  qmap-video video_before.png -o out --style QMap_F_Half_Tone --mark-scale 80 --antialias
// (out/frame_0001.png is docs/images/video_after.png).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.8, 0> angle 45 }
light_source { <-5, 5, -3> rgb 1.3 area_light 1*x, 1*z, 3, 3 adaptive 1 jitter }
plane { y, 0 pigment { rgb 0.6 } finish { diffuse 0.8 } }
plane { z, 4 pigment { rgb 0.35 } finish { diffuse 0.8 } }
sphere { <-1.3, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.5, 0.4> } finish { diffuse 0.8 specular 0.3 } }
cone { <0.4, 0, 0.6>, 0.7, <0.4, 1.9, 0.6>, 0 pigment { rgb <0.9, 0.85, 0.5> } finish { diffuse 0.8 } }
torus { 0.55, 0.22 rotate <70, 20, 0> translate <1.7, 0.72, -0.4> pigment { rgb <0.5, 0.65, 0.95> } finish { diffuse 0.8 specular 0.4 } }
