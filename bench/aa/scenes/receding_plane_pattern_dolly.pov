// File: bench/aa/scenes/receding_plane_pattern_dolly.pov
// Description: receding_plane_pattern.pov with the camera moving forward 0.24 units a frame
//   (as receding_plane_dolly.pov), for the flicker measure of bench/aa_pattern.py.
// Usage: povray-qmap +Ireceding_plane_pattern_dolly.pov +Lbench/aa/scenes +KFI1 +KFF8
#version 3.7;
#declare Camera_Z = 0.24 * max(frame_number - 1, 0);
#include "receding_plane_pattern.pov"
