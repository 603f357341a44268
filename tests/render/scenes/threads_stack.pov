// File: tests/render/scenes/threads_stack.pov
// Description: every stage of the Q-map pipeline at once, for the thread-count test
//   (threads_test.cpp): transform items (scale, rotate, translate, matrix, transform),
//   squiggle with both noise boxes, fracture, explicit slab sets with their own gaps,
//   adaptation of gap and width, a color_map, restore_light,
//   non-default opacities, a stack of two qmaps, and a cut-away (transmitting) style.
//   No area lights, radiosity or media: stock POV-Ray itself is deterministic here.
// Usage: Declare=Plain=1 drops every qmap (stock-renderable).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Plain) #declare Plain = 0; #end
#if (!Plain) #include "qmap.inc" #end

camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 3, -2> color rgb 0.4 shadowless }
background { color rgb <0.6, 0.7, 0.9> }

#if (!Plain)
#declare Pen = qmap {
  scale 0.3
  rotate <0, 30, 10>
  translate <0.1, 0.2, 0.3>
  matrix <1, 0, 0,  0.2, 1, 0,  0, 0, 1,  0, 0, 0>
  transform { rotate x * 5 }
  squiggle {
    amplitude 0.15 wavelength 1
    amplitude_noise  { range <0.5, 1.5> samples 8 period 4 seed 1 }
    wavelength_noise { range <0.8, 1.2> samples 8 period 4 seed 2 }
  }
  fracture { angle 15 period 4 samples 4 seed 3 }
  gap 1 gap_base 2 gap_bands 3
  width 0.2 width_base 2 width_bands 3
  marks { "01111111", "01010101", "00000001" }
  in  { color rgb <0.05, 0.05, 0.2> operators QM_A_ALONE, QM_A_ALONE }
  out { color rgb 1 operators QM_B_ALONE, QM_A_ALONE }
  light_opacity 1
  diffuse_opacity 0.8
}
#declare Dots = qmap {
  scale 0.25
  slab_set { normal <1, 1, 0> origin <0, 0, 0> gap 1 width 0.3 }
  slab_set { normal <0, 1, -1> origin <0.5, 0, 0> }
  gap 0.8 width 0.15
  width_adjust off
  marks { "0001" }
  in  { color_map { [0 color rgb <1, 0, 0>] [1 color rgb <1, 1, 0>] }
        operators QM_A_OVER_B, QM_A_ALONE }
  out { color rgb 0 operators QM_B_ALONE, QM_B_ALONE restore_light on }
}
#end

plane { y, 0
  pigment { checker color rgb 0.8 color rgb 0.5 }
  finish { diffuse 0.8 #if (!Plain) qmap { Pen } #end }
}

sphere { <-1.2, 1, 0>, 1
  pigment { color rgb <1, 0.8, 0.6> }
  finish { diffuse 0.7 specular 0.3 #if (!Plain) qmap { Pen } qmap { Dots } #end }
}

box { <-0.8, 0, -0.8>, <0.8, 1.6, 0.8>
  rotate y * 35 translate <1.4, 0, 0.5>
  pigment { color rgb <0.6, 0.9, 0.6> }
  finish {
    diffuse 0.8
    #if (!Plain)
      qmap {
        scale 0.2
        fracture { angle 25 period 2 samples 3 seed 7 }
        gap 1 width 0.4
        marks { QM_MARK_CROSS_HATCH }
        in  { color rgb 0.1 operators QM_A_ALONE, QM_A_ALONE }
        out { color rgbt <1, 1, 1, 1> operators QM_A_ALONE, QM_A_ALONE }
      }
    #end
  }
}
