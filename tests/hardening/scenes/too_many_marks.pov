// expect: error
// The mark table is bounded: at most 256 mark expressions (libqmap kMaxMarks).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, 1 pigment { rgb 0.8 }
  finish { qmap { marks { #for (I, 0, 299) "01111111", #end } } } }
