"""qmap-farm: render a POV-Ray animation as a Slurm job array, frame by frame.

The package behind tools/qmap-farm/qmap-farm (the entry point users run):
  cli            the command line (argparse) and the dispatch to the commands
  common         messages, exit codes, running a program
  animation      frame range, clock and file names, as POV-Ray computes them; .ini reading
  frames         the frames on disk: finished, damaged, found in a folder
  slurm          the task script (task.sh, filled in at run time), sbatch, squeue, sacct
  render         `qmap-farm render`: submit, wait, report
  media          contact sheet (oiiotool) and video (ffmpeg)
  local_cluster  `qmap-farm local-cluster`: a single-node Slurm cluster on localhost
See tools/qmap-farm/README.md.
"""
