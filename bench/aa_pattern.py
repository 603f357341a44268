#!/usr/bin/env python3
"""bench/aa.sh's measurements for binary textures from patterns (docs/qmap-reference.md,
section 15): RMSE against a 16-samples-per-pixel reference with the filter off, moire on the
receding plane, flicker over its 8-frame dolly, render time and instructions, for the same
five methods (1 spp and +A0.3, filter off and on). The scenes are aa.py's tone sphere and
receding plane drawn with pattern textures instead of slabs (bench/aa/scenes/*_pattern.pov):
the engraving dither function of QMap_Line_Engraving on the sphere, the stroke texture of
QMap_Tonal_Art_Map on the plane.

Usage: bench/aa_pattern.py [--quick] [aa.py's other options]
  writes bench/results/aa-pattern/aa*.md (.csv) and build/bench/aa*/ (the renders); the
  crops picture goes to docs/images/aa_pattern_crops.png (full run) or beside the renders.
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import aa  # noqa: E402

# The same keys and titles as aa.py's scenes (its report reads them), other scene files.
aa.STILLS = [("tone_sphere", "tone_sphere_pattern.pov", "tone sphere"),
             ("receding_plane", "receding_plane_pattern.pov", "receding plane")]
aa.DOLLY = ("receding_plane_dolly", "receding_plane_pattern_dolly.pov", "receding plane, 8-frame dolly")

if __name__ == "__main__":
    if not any(a.startswith("--out") for a in sys.argv[1:]):
        sys.argv += ["--out", os.path.join(HERE, "results", "aa-pattern")]
    if not any(a.startswith("--crops") for a in sys.argv[1:]) and "--quick" not in sys.argv and "--smoke" not in sys.argv:
        sys.argv += ["--crops", os.path.join(os.path.dirname(HERE), "docs", "images", "aa_pattern_crops.png")]
    aa.main()
