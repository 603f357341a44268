// expect: error
// lambda Lambda = 1e-200 * 1e-200 = 0: Eq. 5 divided by zero (checkSquiggleWavelength).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location -3*z look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, 1 pigment { rgb 0.8 }
  finish { qmap { squiggle { amplitude 0.2 wavelength 1e-200 wavelength_noise { range <1e-200, 1e-200> } } } } }
