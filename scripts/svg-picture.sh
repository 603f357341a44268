#!/usr/bin/env bash
# File: scripts/svg-picture.sh
# The README's plotter picture, docs/images/svg_plot.png: a raster drawing (left) and
# qmap-svg's SVG of it rasterised by rsvg-convert (right), side by side on white. From the
# demo still life rendered by povray-qmap with its AOV layers (+QAV) at 640x480 when the
# built povray-qmap writes them, else from the synthetic hatched sphere of
# tools/qmap-svg/test_aov.h at 400x300 (qmap-svg-testdata). Needs a built tree,
# rsvg-convert (librsvg2-bin) and oiiotool (openimageio-tools).
#   scripts/svg-picture.sh [BUILD_DIR]      default build
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=$build/svg-picture
rm -rf "$out"; mkdir -p "$out"
export HOME="$build/povray-home"   # povray.conf that permits the tree
w=640 h=480
pov=${QMAP_SVG_POVRAY:-$build/bin/povray-qmap}   # another povray-qmap: QMAP_SVG_POVRAY=...
if "$pov" +I"$root/scenes/demo_still_life.pov" +O"$out/raster.png" +W$w +H$h \
     -D -GA +L"$root/include_files" +QAV"$out/layers.exr" > "$out/render.log" 2>&1 &&
   [ -s "$out/layers.exr" ]; then
  echo "svg-picture: the demo still life, ${w}x${h}, with its AOV layers"
else
  w=400 h=300
  echo "svg-picture: povray-qmap writes no AOV layers (+QAV): the synthetic sphere, ${w}x${h}"
  "$build/bin/qmap-svg-testdata" "$out" "${w}x${h}"
  mv "$out/sphere.exr" "$out/layers.exr"
  oiiotool "$out/layers.exr" --ch R,G,B --colorconvert linear sRGB -o "$out/raster.png"
fi
"$build/bin/qmap-svg" "$out/layers.exr" -o "$out/drawing.svg" --paper "${w}x${h}mm" --margin 0 --stats
rsvg-convert -w $w -h $h -b white "$out/drawing.svg" -o "$out/plot.png"
# side by side: an SVG that holds both pictures (rsvg-convert reads images beside it)
W=$((2 * w + 16))
cat > "$out/side_by_side.svg" <<SVG
<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="$W" height="$h">
<rect width="$W" height="$h" fill="#ffffff"/>
<image x="0" y="0" width="$w" height="$h" xlink:href="raster.png"/>
<image x="$((w + 16))" y="0" width="$w" height="$h" xlink:href="plot.png"/>
</svg>
SVG
rsvg-convert -b white "$out/side_by_side.svg" -o "$out/side_by_side.png"
oiiotool "$out/side_by_side.png" --ch R,G,B -o "$root/docs/images/svg_plot.png"
echo "svg-picture: wrote docs/images/svg_plot.png"
