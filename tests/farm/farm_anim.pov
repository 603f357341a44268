// tests/farm/farm_anim.pov: a tiny Q-mapped animation for the qmap-farm tests.
// Render it directly (frames 0..11, the clock running 0..1):
//   povray-qmap +Ifarm_anim.pov +KFI0 +KFF11 +W96 +H72
// Every frame differs from the others (the sphere's hatching turns with the clock).
// Frames Farm_Slow_Frame and Farm_Slow_Frame_2 (default 5 and 8; -1 for none) spend a few
// seconds more in the parser, so that a test can kill their tasks while they are being made.
#version 3.7;
#include "qmap.inc"
global_settings { assumed_gamma 1.0 }

#ifndef (Farm_Slow_Frame) #declare Farm_Slow_Frame = 5; #end
#ifndef (Farm_Slow_Loops) #declare Farm_Slow_Loops = 1500000; #end
#ifndef (Farm_Slow_Frame_2) #declare Farm_Slow_Frame_2 = 8; #end
#if (frame_number = Farm_Slow_Frame | frame_number = Farm_Slow_Frame_2)
  #declare Farm_I = 0;
  #while (Farm_I < Farm_Slow_Loops) #declare Farm_I = Farm_I + 1; #end
#end

camera { location <0, 0.6, -4> look_at 0 angle 40 right x * image_width / image_height }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.6, 0.65, 0.7> }

sphere { 0, 1
  pigment { color rgb <0.8, 0.35, 0.2> }
  finish {
    diffuse 0.8
    qmap {
      scale 0.08
      gap 1 gap_base 2 gap_bands 3 width 0.25
      marks { "01111111", "00000001" }
      in  { color rgb 0 operators QM_A_ALONE, QM_A_ALONE }
      out { color rgb 1 operators QM_A_ALONE, QM_A_ALONE }
    }
  }
  rotate <20, 360 * clock, 0>
}
box { <-2, -1.3, -1>, <2, -1, 2> pigment { color rgb 0.9 } translate x * (clock - 0.5) }
