// povray-qmap demo: a cross-hatched CSG still life.
// Render: scripts/demo.sh   (or povray-qmap +Iscenes/demo_still_life.pov +W640 +H480)
// From any folder, the installed copy: povray-qmap +I/usr/share/doc/povray-qmap/examples/demo_still_life.pov +Odemo_still_life.png +W640 +H480
//
// Every surface carries one Q-map that draws ink where the light is dark:
// the gap between slabs shrinks in darker bands (gap_base, gap_bands) and the
// mark expression switches from hatching to cross-hatching as it darkens.
#version 3.7;
#include "qmap.inc"

global_settings { assumed_gamma 1.0 }

camera { location <3.2, 2.6, -5.2> look_at <0, 0.75, 0> angle 38 }
light_source { <-6, 9, -5> color rgb 1.0 }
light_source { <6, 4, -8> color rgb 0.25 shadowless }
background { color rgb 1 }

// Ink on paper: black marks, white paper, no trace of the photographic colour.
// Declare=Tone=0: the paper's Eq. 9 (the widths as written) in place of tone-true marks.
#ifndef (Tone) #declare Tone = 1; #end
#declare Ink = qmap {
  scale 0.06
  gap 1  gap_base 1.5  gap_bands 5
  width 0.22
  marks { "01111111", "00111111", "00110011", "00110011", "00000000" }
                 // darkest: three sets; then two; then one; the highlights stay paper
  tone Tone      // as much ink as the light's tone asks for (docs/qmap-reference.md 5.10)
  in  { color rgb <0.08, 0.07, 0.06>  operators QM_A_ALONE, QM_A_ALONE }
  out { color rgb <1, 0.99, 0.96>     operators QM_A_ALONE, QM_A_ALONE }
}

// Lines (docs/qmap-reference.md section 14): profiles heavier than creases,
// as on the paper's crate, and where the objects stand on the table.
// Declare=Lines=0 leaves them out (bench/lines.sh).
// Declare=Photo=1 draws the same finish's lit colour L instead, without lines, for the tone
// test (tests/docs/still_life_tone_test.sh).
#ifndef (Lines) #declare Lines = 1; #end
#ifndef (Photo) #declare Photo = 0; #end
#if (Photo) #declare Lines = 0; #declare Ink = qmap { QMap_Photoreal } #end
#declare Paper = finish {
  ambient 0.08 diffuse 0.85 qmap { Ink }
  #if (Lines) lines {
    profile  { width 0.0045 color rgb <0.08, 0.07, 0.06> }
    inner    { width 0.003 color rgb <0.08, 0.07, 0.06> angle 50 }
    boundary { width 0.003 color rgb <0.08, 0.07, 0.06> }
  } #end
}

// table top
box { <-3, -0.1, -2>, <3, 0, 2>
  pigment { color rgb <0.8, 0.7, 0.55> } finish { Paper }
}

// a bottle: a lathe-like CSG of a cylinder, a sphere shoulder and a neck
union {
  cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.45 }
  sphere { <0, 1.2, 0>, 0.45 }
  cylinder { <0, 1.4, 0>, <0, 2.1, 0>, 0.14 }
  torus { 0.15, 0.04 translate <0, 2.1, 0> }
  pigment { color rgb <0.3, 0.6, 0.35> }
  finish { Paper }
  translate <-0.9, 0, 0.4>
}

// a cored block: box minus a cylinder
difference {
  box { <-0.6, 0, -0.6>, <0.6, 0.8, 0.6> }
  cylinder { <0, 0.4, -1>, <0, 0.4, 1>, 0.28 }
  pigment { color rgb <0.75, 0.45, 0.3> }
  finish { Paper }
  rotate <0, 25, 0>
  translate <0.8, 0, -0.1>
}

// a ball in front
sphere { <0, 0.35, 0>, 0.35
  pigment { color rgb <0.8, 0.8, 0.85> }
  finish { Paper }
  translate <0.1, 0, -1.2>
}

// back wall
plane { z, 3
  pigment { color rgb 0.9 } finish { Paper }
}
