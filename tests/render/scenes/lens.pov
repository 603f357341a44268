// Ray differentials through a glass sphere (issue 29), measured by
// tests/render/differentials_test.cpp. A glass ball (radius 1 at the origin,
// no surface colour: pigment rgbf 1, no reflection) in front of a white wall
// at z = 4 made of two boxes that meet at x = 0, seen from <0, 0, -6>. The
// wall's finish has a Q-map (filter on: ray cones) and, with Lines=1, a
// boundary line where the boxes meet, so one straight line runs through the
// middle of the lens and is seen directly above and below it. Declares:
//   Ior    the glass's ior [1.5]
//   Lens   1 the glass ball (0: the wall alone) [1]
//   Mirror 1: the ball is a mirror instead (pigment rgb 0, reflection 1), and
//          a second wall like the first at z = -8, behind the camera, shows in
//          it [0]
//   Lines  1 the boundary line (0: none) [0]
//   Width  the line's width, a fraction of the image width [0.01]
// The camera's right vector follows the image's aspect ratio (angle 30), so
// the test can make the camera's rays exactly.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 8 }
#ifndef (Ior)   #declare Ior = 1.5;    #end
#ifndef (Lens)  #declare Lens = 1;     #end
#ifndef (Lines) #declare Lines = 0;    #end
#ifndef (Width) #declare Width = 0.01; #end
#ifndef (Mirror) #declare Mirror = 0;  #end

camera { location <0, 0, -6> look_at <0, 0, 0> angle 30 right x*image_width/image_height up y }
background { rgb 0 }

#if (Mirror)
  sphere { 0, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0 specular 0 phong 0 reflection 1 } }
#elseif (Lens)
  sphere { 0, 1 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 specular 0 phong 0 }
    interior { ior Ior } }
#end

#declare Wall = finish {
  ambient 1 diffuse 0
  // a Q-map whose slabs are parallel to the wall and miss it (z = 3.75,
  // 4.25, ...): the wall stays white (out), and the hook sees the footprint
  // at every point of it (filter on: ray cones)
  qmap { translate z * 0.25 gap 0.5 width 0.02 slab_set { normal z } in { color rgb 0.5 } out { color rgb 1 } filter on }
  #if (Lines)
    lines { boundary { width Width color rgb <0, 0, 1> } profile off inner off }
  #end
}
box { <-6, -6, 4>, <0, 6, 5> pigment { rgb 1 } finish { Wall } }
box { <0, -6, 4>, <6, 6, 5> pigment { rgb 1 } finish { Wall } }
#if (Mirror)
  box { <-20, -20, -9>, <0, 20, -8> pigment { rgb 1 } finish { Wall } }
  box { <0, -20, -9>, <20, 20, -8> pigment { rgb 1 } finish { Wall } }
#end
