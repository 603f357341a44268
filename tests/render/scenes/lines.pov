// Feature lines (issue 16), measured by tests/render/lines_test.cpp.
// Flat white objects (ambient 1, diffuse 0) on a green background; lines in
// one colour per kind: profile black, inner red, boundary blue, so the test
// tells the kinds apart by colour. Declares:
//   Scene  0 round object (Shape 0 sphere, 1 isosurface, 2 blob, 3 mesh2 with smooth
//          normals, 4 the same mesh2 flat), radius 1 at the origin
//          1 a cube <-1,-1,-1>..<1,1,1> made of two CSG halves, seen from <3, 4, -5>
//          2 a cylinder <0,-1,0>..<0,1,0>, radius 1, seen from <0, 3, -6>
//          3 a cylinder (radius 0.8, y 0..1.5) standing on a box (y -1..0), two objects
//          4 a cube behind a glass sphere (Glass 0: no sphere)
//          5 dashed (Q-mapped) profile of a sphere, orthographic camera, the
//            sphere translated by <0, Shift, 0> with its texture; Pattern 1: the
//            line style's Q-map draws the same dashes from a pattern (gradient y)
//   Lines  1 lines on (0: the same scene without them)
//   Width  the lines' width, a fraction of the image width [0.01]
//   Angle  the inner lines' crease angle [45]
//          6 a floor plane to the horizon (the middle row) and a sphere on it
//   Declared  1: the line style is declared (#declare Style = lines { ... }) and
//          used as lines { Style }; 2: lines { Style inner off }
//   Shell  1: scene 0 also has a no_image sphere just around the object, which
//          neither the camera nor the stencil rays may see
// The camera's right vector follows the image's aspect ratio, so the test can
// project points exactly.
#version 3.7;
global_settings { assumed_gamma 1 }
#ifndef (Scene) #declare Scene = 0; #end
#ifndef (Shape) #declare Shape = 0; #end
#ifndef (Lines) #declare Lines = 1; #end
#ifndef (Width) #declare Width = 0.01; #end
#ifndef (Glass) #declare Glass = 1; #end
#ifndef (Shift) #declare Shift = 0; #end
#ifndef (Angle) #declare Angle = 45; #end
#ifndef (Shell) #declare Shell = 0; #end
#ifndef (Pattern) #declare Pattern = 0; #end
#ifndef (Declared) #declare Declared = 0; #end

background { rgb <0, 1, 0> }

#declare Ink = finish {
  ambient 1 diffuse 0
  #if (Lines)
    #if (Declared)
      // the same style declared (a copy of a copy), then used as it is or changed
      #declare Style0 = lines {
        profile  { width Width color rgb 0 }
        inner    { width Width color rgb <1, 0, 0> angle Angle }
        boundary { width Width color rgb <0, 0, 1> }
      }
      #declare Style = Style0
      #if (Declared = 1) lines { Style } #else lines { Style inner off } #end
    #else
    lines {
      profile  { width Width color rgb 0 }
      inner    { width Width color rgb <1, 0, 0> angle Angle }
      boundary { width Width color rgb <0, 0, 1> }
    }
    #end
  #end
}
#declare Paper = texture { pigment { rgb 1 } finish { Ink } }

#switch (Scene)
#case (0)
  camera { location <0, 0, -5> look_at <0, 0, 0> angle 40 right x*image_width/image_height up y }
  #if (Shell) sphere { 0, 1.02 pigment { rgb <1, 0, 1> } no_image } #end
  #switch (Shape)
  #case (0) sphere { 0, 1 texture { Paper } } #break
  #case (1)
    isosurface { function { x*x + y*y + z*z - 1 } contained_by { box { -1.2, 1.2 } } max_gradient 2.5
      accuracy 0.0001 texture { Paper } }
  #break
  #case (3) #case (4)
    // a UV sphere of 24 x 12 quads (facets 15 degrees apart), with its
    // normals (Shape 3: smooth) or without (Shape 4: flat facets)
    #declare NU = 24; #declare NV = 12;
    mesh2 {
      vertex_vectors { NU * (NV + 1),
        #for (j, 0, NV) #for (i, 0, NU - 1)
          <sin(pi * j / NV) * cos(2 * pi * i / NU), cos(pi * j / NV), sin(pi * j / NV) * sin(2 * pi * i / NU)>,
        #end #end }
      #if (Shape = 3)
        normal_vectors { NU * (NV + 1),
          #for (j, 0, NV) #for (i, 0, NU - 1)
            <sin(pi * j / NV) * cos(2 * pi * i / NU), cos(pi * j / NV), sin(pi * j / NV) * sin(2 * pi * i / NU)>,
          #end #end }
      #end
      face_indices { 2 * NU * NV,
        #for (j, 0, NV - 1) #for (i, 0, NU - 1)
          #local A = j * NU + i; #local B = j * NU + mod(i + 1, NU);
          <A, B, A + NU>, <B, B + NU, A + NU>,
        #end #end }
      texture { Paper }
    }
  #break
  #case (2)
    // one component: field (1 - (r/R)^2)^2 = threshold 0.5 at r = R sqrt(1 - sqrt(0.5)) = 1
    blob { threshold 0.5 sphere { 0, 1 / sqrt(1 - sqrt(0.5)), 1 } texture { Paper } }
  #break
  #end
#break
#case (1)
  camera { location <3, 4, -5> look_at <0, 0, 0> angle 40 right x*image_width/image_height up y }
  union {
    box { <-1, -1, -1>, <0, 1, 1> }
    box { <0, -1, -1>, <1, 1, 1> }
    texture { Paper }
  }
#break
#case (2)
  camera { location <0, 3, -6> look_at <0, 0, 0> angle 40 right x*image_width/image_height up y }
  cylinder { <0, -1, 0>, <0, 1, 0>, 1 texture { Paper } }
#break
#case (3)
  camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 40 right x*image_width/image_height up y }
  box { <-2, -1, -2>, <2, 0, 2> texture { Paper } }
  cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.8 texture { Paper } }
#break
#case (4)
  camera { location <0, 0, -6> look_at <0, 0, 0> angle 40 right x*image_width/image_height up y }
  box { -0.6, 0.6 rotate <25, 35, 0> translate <0, 0, 2.5> texture { Paper } }
  #if (Glass)
    sphere { <0, 0, -1>, 1.2 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } interior { ior 1.15 } }
  #end
#break
#case (5)
  // 60 pixels per unit at 320x240: right 16/3, up 4
  camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x*16/3 up y*4 }
  sphere { 0, 1.5
    pigment { rgb 1 }
    finish {
      ambient 1 diffuse 0
      lines {
        profile { width 0.01 color rgb 0 } inner off boundary off
        // dashes 0.2 long every 0.4 along y, fixed to the sphere
        #if (Pattern)
          qmap { pattern { gradient y frequency 2.5 threshold 0.5 } filter off }
        #else
          qmap { slab_set { normal y } gap 0.4 width 0.2 width_adjust off marks { "01" } filter off }
        #end
      }
    }
    translate <0, Shift, 0>
  }
#break
#case (6)
  // a floor plane to the horizon, with a sphere standing on it: the camera
  // 1 above the floor looks level, so the horizon is the image's middle row
  camera { location <0, 1, -6> look_at <0, 1, 0> angle 40 right x*image_width/image_height up y }
  plane { y, 0 texture { Paper } }
  sphere { <0, 1, 0>, 1 texture { Paper } }
#break
#end
