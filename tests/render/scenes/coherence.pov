// File: tests/render/scenes/coherence.pov
// Description: frame-to-frame coherence (qmap-block.md: "The Q-map is fixed to the
//   object"). A sphere with a torus round it, hatched with every transform stage
//   (qmap transform items, squiggle, fracture).
// Usage (command line):
//   Declare=Move=0|1     1: object, camera and light all transformed by the same Motion
//   Declare=Attach=0|1   1: Motion written after the texture, so the texture (and its
//                        qmap) moves with the object; 0: Motion written before the
//                        texture, so the texture stays in world space (a negative control)
//   Declare=Plain=1      no qmap (stock-renderable)
#version 3.7;
global_settings { assumed_gamma 1.0 }

#ifndef (Move)   #declare Move = 1;   #end
#ifndef (Attach) #declare Attach = 1; #end
#ifndef (Plain)  #declare Plain = 0;  #end

#declare Motion = transform { rotate <25, -40, 10> translate <0.7, -0.4, 1.3> }

camera {
  location <0, 0.5, -5> look_at <0, 0, 0> angle 45
  #if (Move) transform { Motion } #end
}
light_source { <-4, 6, -5> color rgb 1 #if (Move) transform { Motion } #end }
background { color rgb <0.2, 0.4, 0.2> }

#declare Shape = union {
  sphere { <0, 0, 0>, 1 }
  torus { 1.4, 0.25 rotate x * 30 }
}

#declare Tex = texture {
  pigment { color rgb 1 }
  finish {
    ambient 0.05 diffuse 0.9
    #if (!Plain)
      qmap {
        rotate <10, 20, 0> scale 0.5
        squiggle { amplitude 0.05 wavelength 0.4
                   amplitude_noise { range <0.5, 1.5> samples 4 period 2 seed 1 } }
        fracture { angle 10 period 2 samples 4 seed 3 }
        gap 0.2 gap_base 2 gap_bands 3 width 0.05
        marks { "01111111" }
        in  { color rgb 0 }
        out { color rgb 1 }
      }
    #end
  }
}

#if (Attach)
  object { Shape texture { Tex } #if (Move) transform { Motion } #end }
#else
  object { Shape #if (Move) transform { Motion } #end texture { Tex } }
#end
