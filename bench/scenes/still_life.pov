// Benchmark still life (bench/run.sh): every surface carries the same finish, and with
// QM_Mode > 0 every surface is Q-mapped. A photographic still life of moderate cost: two
// lights (one with shadows), procedural pigments, phong highlights, one mirror-like ball
// (reflected views are Q-mapped too), CSG.
//   povray-qmap +Ibench/scenes/still_life.pov Declare=QM_Mode=1 +W640 +H480
#version 3.7;
#include "bench_common.inc"

global_settings { assumed_gamma 1.0 max_trace_level 5 }

camera { location <3.2, 2.6, -5.2> look_at <0, 0.75, 0> angle 38 }
light_source { <-6, 9, -5> color rgb 1.0 }
light_source { <6, 4, -8> color rgb 0.3 shadowless }
background { color rgb <0.9, 0.92, 1> }

#declare Bench_Finish = finish { ambient 0.08 diffuse 0.8 phong 0.3 phong_size 40 Bench_QMaps() }

// table top: wood
box { <-3, -0.1, -2>, <3, 0, 2>
  pigment { wood turbulence 0.1 scale 0.3 rotate <0, 90, 3>
            color_map { [0 color rgb <0.75, 0.55, 0.35>] [1 color rgb <0.5, 0.3, 0.15>] } }
  finish { Bench_Finish }
}

// a bottle: cylinder, sphere shoulder, neck, lip
union {
  cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.45 }
  sphere { <0, 1.2, 0>, 0.45 }
  cylinder { <0, 1.4, 0>, <0, 2.1, 0>, 0.14 }
  torus { 0.15, 0.04 translate <0, 2.1, 0> }
  pigment { color rgb <0.3, 0.6, 0.35> }
  finish { Bench_Finish }
  translate <-0.9, 0, 0.4>
}

// a cored block: box minus a cylinder
difference {
  box { <-0.6, 0, -0.6>, <0.6, 0.8, 0.6> }
  cylinder { <0, 0.4, -1>, <0, 0.4, 1>, 0.28 }
  pigment { granite scale 0.5 color_map { [0 color rgb <0.8, 0.5, 0.35>] [1 color rgb <0.6, 0.35, 0.25>] } }
  finish { Bench_Finish }
  rotate <0, 25, 0>
  translate <0.8, 0, -0.1>
}

// a polished ball in front
sphere { <0, 0.35, 0>, 0.35
  pigment { color rgb <0.8, 0.8, 0.85> }
  finish { Bench_Finish reflection 0.3 }
  translate <0.1, 0, -1.2>
}

// an apple-ish blob of spheres
union {
  sphere { <0, 0.25, 0>, 0.25 }
  sphere { <0.12, 0.3, 0.05>, 0.2 }
  pigment { bozo scale 0.1 color_map { [0 color rgb <0.8, 0.15, 0.1>] [1 color rgb <0.9, 0.6, 0.2>] } }
  finish { Bench_Finish }
  translate <-1.6, 0, -0.9>
}

// back wall
plane { z, 3
  pigment { color rgb 0.9 } finish { Bench_Finish }
}
