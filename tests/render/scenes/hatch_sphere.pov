// File: tests/render/scenes/hatch_sphere.pov
// Description: a white, diffusely lit sphere on a green background, for the tone and
//   marks-nesting tests (hatch_test.cpp). Stock POV-Ray renders Style 0.
// Usage (command line):
//   Declare=Style=0          plain sphere, no qmap (stock-renderable)
//   Declare=Style=1          adapting hatch: gap 0.1 gap_base 2 gap_bands 4 width 0.025,
//                            in black, out white, default operators
//   Declare=Adjust=0|1       Style 1 with width_adjust off (0) or on (1, the default) [1]
//   Declare=Mark_Scale=S     Style 1's qmap scaled by S (finer marks for S < 1) [1]
//   Declare=Filter=0|1       Style 1's marks binary (0: the paper's model, what the tone and
//                            nesting tests measure) or filtered over the pixel (1) [0]
//   Declare=Mark_Index=N     marks for Style 1: 0 "00000001" dots, 1 "01010101" set 0,
//                            2 "01111111" cross-hatch [2]
//   Declare=Style=2          the sphere with qmap { QMap_Photoreal } (qmap_inc_test.cpp)
//   Declare=Style=3/4        QMap_Blend(...) at T = 0 and the explicit style A it must equal
//   Declare=Style=5/6        QMap_Blend(...) at T = 1 and the explicit style B it must equal
//   Declare=Style=7          a #declared QMap_Cross_Hatch_Block(0.25, rgb 0), modified by
//                            scale 0.1
//   Declare=Style=8          Style 7 through the deprecated name QMap_Hatch (must be equal)
#version 3.7;
global_settings { assumed_gamma 1.0 }

#ifndef (Style)      #declare Style = 0;      #end
#ifndef (Mark_Index) #declare Mark_Index = 2; #end
#ifndef (Adjust)     #declare Adjust = 1;     #end
#ifndef (Mark_Scale) #declare Mark_Scale = 1; #end
#ifndef (Filter)     #declare Filter = 0;     #end
#if (Style >= 2)
  #include "qmap.inc"
#end
#if (Style = 7)
  #declare Hatch_Pen = QMap_Cross_Hatch_Block(0.25, rgb 0)
#end
#if (Style = 8)
  #declare Hatch_Pen = QMap_Hatch(0.25, rgb 0)
#end

// right/up explicit: hatch_test.cpp re-traces this camera to predict the marks
camera { location <0, 0, -4> right x * 4/3 up y look_at <0, 0, 0> angle 40 }
light_source { <-3, 4, -5> color rgb 1 }
background { color rgb <0, 1, 0> }

sphere { <0, 0, 0>, 1
  pigment { color rgb 1 }
  finish {
    ambient 0 diffuse 0.9
    #switch (Style)
      #case (1)
        qmap {
          scale Mark_Scale
          gap 0.1 gap_base 2 gap_bands 4
          width 0.025
          #if (!Adjust) width_adjust off #end
          filter Filter
          #switch (Mark_Index)
            #case (0) marks { "00000001" } #break
            #case (1) marks { "01010101" } #break
            #else     marks { "01111111" }
          #end
          in  { color rgb 0 }
          out { color rgb 1 }
        }
      #break
      #case (2)
        qmap { QMap_Photoreal }
      #break
      #case (3)
        QMap_Blend(0.1, 0.02, rgb <0.2, 0, 0>, 0.3, 0.05, rgb <0, 0, 0.6>, 0)
      #break
      #case (4)
        qmap { gap 0.1 width 0.02 marks { "01111111" }
               in { color rgb <0.2, 0, 0> operators 1, 1 } out { color rgb 1 operators 1, 1 } }
      #break
      #case (5)
        QMap_Blend(0.1, 0.02, rgb <0.2, 0, 0>, 0.3, 0.05, rgb <0, 0, 0.6>, 1)
      #break
      #case (6)
        qmap { gap 0.3 width 0.05 marks { "01111111" }
               in { color rgb <0, 0, 0.6> operators 1, 1 } out { color rgb 1 operators 1, 1 } }
      #break
      #case (7)
      #case (8)
        qmap { Hatch_Pen scale 0.1 }
      #break
    #end
  }
}
