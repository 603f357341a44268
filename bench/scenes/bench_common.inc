// bench_common.inc: the mode switch of the benchmark scenes (bench/run.sh).
// QM_Mode comes from the command line (Declare=QM_Mode=n); 0 (or unset) = no qmap at all.
#ifndef (QM_Mode) #declare QM_Mode = 0; #end
#if (QM_Mode > 0)
  #include "bench_qmaps.inc"
#else
  #macro Bench_QMaps() #end
#end
