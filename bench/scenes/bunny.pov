// Benchmark mesh scene (bench/run.sh): the Stanford bunny (bunny00.off from libcgal-demo,
// 75408 triangles, converted by qmap-mesh into bunny.inc) on a floor; with QM_Mode > 0 the
// bunny and the floor are Q-mapped. One shadowed key light, one shadowless fill.
//   povray-qmap +Ibench/scenes/bunny.pov +L<dir of bunny.inc> Declare=QM_Mode=1 +W640 +H480
#version 3.7;
#include "bench_common.inc"
#include "bunny.inc"

global_settings { assumed_gamma 1.0 }

camera { location <0.7, 0.55, -2.2> look_at <0, -0.05, 0> angle 36 }
light_source { <-3, 5, -4> color rgb 1.0 }
light_source { <4, 2, -5> color rgb 0.35 shadowless }
background { color rgb <0.9, 0.92, 1> }

// Declare=Lines=1 adds feature lines (bench/lines.sh); off by default.
#ifndef (Lines) #declare Lines = 0; #end
#declare Bench_Finish = finish {
  ambient 0.08 diffuse 0.8 phong 0.3 phong_size 40 Bench_QMaps()
  #if (Lines) lines { profile { width 0.0045 } inner { width 0.003 angle 50 } boundary { width 0.003 } } #end
}

object { Bunny
  pigment { color rgb <0.85, 0.8, 0.7> }
  finish { Bench_Finish }
}

plane { y, -0.387
  pigment { color rgb <0.7, 0.75, 0.8> }
  finish { Bench_Finish }
}
