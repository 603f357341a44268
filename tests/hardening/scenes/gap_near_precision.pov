// expect: ok
// Gaps near and below the precision of the coordinates (gap 1e-9 .. 1e-300 at |p| ~ 1e3):
// well defined (no loop, no division by zero, no NaN); below precision the slabs become
// a fixed rounding pattern (docs/qmap-reference.md, "Precision").
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1000, 1000, 997> look_at <1000, 1000, 1000> }
light_source { <1002, 1003, 996> color rgb 1 }
#declare G = array[4] { 1e-9, 1e-13, 1e-17, 1e-300 }
#for (I, 0, 3)
  sphere { <1000 + (I - 1.5) * 0.6, 1000, 1000>, 0.28 pigment { rgb 0.8 }
    finish { qmap { gap G[I] width G[I] / 3 } } }
#end
