// expect: error
// gap 1 * gap_base 1e-300 ^ 3 underflows to 0 in the top band: SlabSets::adapt
// divided by zero before libqmap's checkAdaptive (fuzz/qmap_params_fuzz.cpp).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, 1 pigment { rgb 0.8 } finish { qmap { gap 1 gap_base 1e-300 gap_bands 4 } } }
