// expect: ok
// A valid slab_set normal whose |m|^2 underflows: glm::normalize gave NaN (now unitNormal).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, 1 pigment { rgb 0.8 }
  finish { qmap { scale 0.05 slab_set { normal <1e-200, 0, 0> } slab_set { normal <0, 1e200, 1e200> } marks { "0111" } } } }
