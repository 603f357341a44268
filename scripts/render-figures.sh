#!/usr/bin/env bash
# File: scripts/render-figures.sh
# Renders the small pictures of docs/figures.md (docs/images/figures/*.png) from the
# figure scenes in scenes/, with the built povray-qmap, at one sample per pixel (the
# filtered marks need no antialiasing). Needs a finished build (the meshes of the mesh scenes
# are made by the build, in <build>/scenes/meshes, which is on povray-qmap's library path).
# Usage: scripts/render-figures.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-${QMAP_BUILD_DIR:-$root/build}}" && pwd)
pov="$build/bin/povray-qmap"
compare="$build/bin/qmap-compare"
out="$root/docs/images/figures"
for b in "$pov" "$compare"; do
  [ -x "$b" ] || { echo "render-figures: no $b (build first)" >&2; exit 1; }
done
mkdir -p "$out"
# POV-Ray's restricted I/O writes only below "." and /tmp: render in a scratch directory
# with the build's HOME (its povray.conf permits the sources and the build tree).
tmp=$(mktemp -d /tmp/render-figures.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

# render SCENE_STEM OUTPUT_NAME WIDTH HEIGHT [povray options...]
render() {
  local stem=$1 name=$2 w=$3 h=$4
  shift 4
  if ! (cd "$tmp" && HOME="$build/povray-home" "$pov" +I"$root/scenes/$stem.pov" \
          +O"$tmp/$name.png" +W"$w" +H"$h" -D -GA +WT2 "$@" >"$tmp/$name.log" 2>&1); then
    echo "render-figures: $stem failed:" >&2
    tail -n 8 "$tmp/$name.log" >&2
    exit 1
  fi
  # POV-Ray writes the render date into every PNG: keep a picture whose pixels are unchanged
  if [ -f "$out/$name.png" ] && "$compare" "$out/$name.png" "$tmp/$name.png" >/dev/null 2>&1; then
    echo "render-figures: $out/$name.png (unchanged)"
  else
    cp "$tmp/$name.png" "$out/$name.png"
    echo "render-figures: $out/$name.png"
  fi
}

# every picture at its scene header's size (issue 31: at 160 to 400 pixels every mark was one
# pixel wide)
render fig01_style_animation fig01_clock0   320 320 +K0
render fig01_style_animation fig01_clock025 320 320 +K0.25
render fig01_style_animation fig01_clock05  320 320 +K0.5
render fig01_style_animation fig01_clock1   320 320 +K1
render fig02_scivis_isosurface fig02        640 480
render fig03_cartoon fig03                  640 400
render fig03_face fig03_face_clock0         480 360 +K0
render fig03_face fig03_face                480 360 +K0.5
render fig03_face fig03_face_clock1         480 360 +K1
render fig05_voxel_slabs fig05              320 240
render fig06_transform_stages fig06         720 240
render fig07_squiggle_fracture fig07        640 480
render fig08_slab_sets fig08                1200 300
render fig09_mark_expressions fig09         800 600
render fig10_binary_textures fig10          720 480
render fig11_still_life fig11               640 480
render fig13_colour_composition fig13       640 400
render fig14_gallery fig14_gallery          800 450
render fig14_style_blend fig14_blend_clock0  320 240 +K0
render fig14_style_blend fig14_blend        640 480 +K0.5
render fig14_style_blend fig14_blend_clock1  320 240 +K1
render fig14_crate fig14_crate              400 300
render fig14_face_mesh fig14_face           400 400
render fig14_bunny_mesh fig14_bunny         640 480
render fig14_falling_bottle fig14_bottle_clock02 480 360 +K0.2
render fig14_falling_bottle fig14_bottle_clock05 480 360 +K0.5
render fig14_falling_bottle fig14_bottle_clock08 480 360 +K0.8
render fig14_falling_bottle fig14_bottle_close 480 360 +K0.35 Declare=Bottle_Follow=1
render fig14_venus_mesh fig14_venus         320 400

# the gallery's 2D video frame: a picture drawn by qmap-video (the tools' demo photograph,
# docs/images/video_before.png, in the line-engraving style)
video=$build/bin/qmap-video
if [ -x "$video" ]; then
  if ! QMAP_POVRAY="$pov" HOME="$build/povray-home" "$video" "$root/docs/images/video_before.png" -o "$tmp/video" \
        --style QMap_F_Line_Engraving --size 640x480 --quiet >"$tmp/video.log" 2>&1; then
    echo "render-figures: qmap-video failed:" >&2
    tail -n 8 "$tmp/video.log" >&2
    exit 1
  fi
  if [ -f "$out/fig14_video_frame.png" ] && "$compare" "$out/fig14_video_frame.png" "$tmp/video/frame_0001.png" >/dev/null 2>&1; then
    echo "render-figures: $out/fig14_video_frame.png (unchanged)"
  else
    cp "$tmp/video/frame_0001.png" "$out/fig14_video_frame.png"
    echo "render-figures: $out/fig14_video_frame.png"
  fi
fi
du -ch "$out"/*.png | tail -n 1
