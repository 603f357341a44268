// AOV output (docs/qmap-reference.md, section 16), measured by tests/render/aov_test.cpp.
// A lit sphere of radius 1 at the origin, 5 units in front of the camera, cross-hatched in
// black on white paper with a red profile line; a plain grey box below it (no Q-map, no
// lines); a blue background. Declares:
//   Filter  1: the hatch's marks are filtered (section 5.8); 0: binary
//   Stack   1 or 2 Q-maps on the sphere (the second a sparse hatch of its own)
//   Photo   1: the sphere without its Q-maps and lines (the photographic render, L)
//   Mirror  1: the box is a mirror that shows the sphere (its hits are not the camera's)
#version 3.7;
global_settings { assumed_gamma 1 }
#ifndef (Filter) #declare Filter = 1; #end
#ifndef (Stack) #declare Stack = 1; #end
#ifndef (Photo) #declare Photo = 0; #end
#ifndef (Mirror) #declare Mirror = 0; #end

camera { location <0, 0, -5> look_at 0 right x * image_width / image_height angle 40 }
light_source { <-6, 8, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.9> }

box { <-2.5, -1.6, -1>, <2.5, -1.2, 1>
  pigment { rgb 0.6 }
  finish { diffuse 0.6 ambient 0.2 #if (Mirror) reflection 0.8 #end }
}

sphere { 0, 1
  pigment { rgb <1, 0.9, 0.8> }
  finish {
    diffuse 0.8 ambient 0.1
    #if (!Photo)
      qmap {
        scale 0.08 rotate <0, 0, 30>
        slab_set { normal x } slab_set { normal y }
        gap 1 gap_base 2 gap_bands 3 width 0.3
        marks { "0111" }
        filter Filter
        in  { color rgb 0 operators 1, 1 }
        out { color rgb 1 operators 1, 1 }
      }
      #if (Stack >= 2)
        qmap {
          scale 0.2 slab_set { normal <1, 1, 0> } gap 1 width 0.15 marks { "01" } filter Filter
          in  { color rgb 0 operators 1, 1 }
          out { color rgb 1 operators 2, 2 }   // paper: the first Q-map's drawing shows through
        }
      #end
      lines { profile { width 0.012 color rgb <1, 0, 0> } inner off boundary off }
    #end
  }
}
