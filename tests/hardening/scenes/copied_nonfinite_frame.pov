// expect: ok
// `qmap { Pen matrix .. }` only moves a copy (QMap::transform), which libqmap does not
// revalidate: a huge matrix gives a non-finite frame. Evaluation must stay finite (no NaN
// pixels, no crash): every point is then simply "out".
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
#declare Pen = qmap { scale 0.05 fracture { angle 20 period 1 samples 4 } }
sphere { 0, 1 pigment { rgb 0.8 }
  finish { qmap { Pen matrix <1e300, 0, 0, 0, 1e300, 0, 0, 0, 1e300, 1e300, 0, 0> scale 1e300 } } }
