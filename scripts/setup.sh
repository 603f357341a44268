#!/usr/bin/env bash
# File: scripts/setup.sh
# Installs every Debian package povray-qmap needs, and turns on apt source
# entries (deb-src) derived from the machine's own apt configuration so that
# `apt-get source povray` works. Idempotent: a second run changes nothing.
set -euo pipefail

[ "$(id -u)" = 0 ] || { echo "setup.sh: run as root (it calls apt-get)" >&2; exit 1; }
export DEBIAN_FRONTEND=noninteractive

# --- deb-src entries: a copy of each enabled deb822 entry with Types: deb-src.
#     No host is written down here: the URIs come from the existing files.
src_list=/etc/apt/sources.list.d/povray-qmap-deb-src.sources
if [ ! -f "$src_list" ]; then
  tmp=$(mktemp)
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    [ "$f" = "$src_list" ] && continue
    grep -q 'debian-archive-keyring' "$f" || continue      # Debian's own archives only
    grep -qE '^Types:.*deb-src' "$f" && continue            # already has sources
    sed -E 's/^Types:.*/Types: deb-src/' "$f" >> "$tmp"
    echo >> "$tmp"
  done
  # one-line format (/etc/apt/sources.list) as well
  if [ -f /etc/apt/sources.list ] && ! grep -qE '^deb-src ' /etc/apt/sources.list; then
    grep -E '^deb ' /etc/apt/sources.list | sed -E 's/^deb /deb-src /' > "${tmp}.list" || true
    [ -s "${tmp}.list" ] && cp "${tmp}.list" /etc/apt/sources.list.d/povray-qmap-deb-src.list
    rm -f "${tmp}.list"
  fi
  if [ -s "$tmp" ]; then cp "$tmp" "$src_list"; fi
  rm -f "$tmp"
fi

PKGS=(
  build-essential cmake ninja-build pkg-config ccache
  libglm-dev libgtest-dev libgmock-dev googletest libbenchmark-dev
  povray povray-includes povray-examples
  autoconf automake autoconf-archive dpkg-dev quilt
  libopenimageio-dev openimageio-tools
  libopenexr-dev   # AOV output, +QAV (render-qmap-aov.patch); povray build-depends on it too
  libcgal-dev libcgal-demo
  fonts-dejavu-core
  librsvg2-bin   # rsvg-convert: the qmap-svg tests rasterise its SVG
  faketime
  slurm-wlm munge
  clang python3 time
  lintian   # ctest install.lintian; 121 packages, ~40 s (measured 2026-12-17)
)
stamp=/var/lib/povray-qmap-setup.stamp
want=$(printf '%s\n' "${PKGS[@]}" | sha1sum | cut -c1-12)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && dpkg -s "${PKGS[@]}" >/dev/null 2>&1; then
  echo "setup.sh: packages already installed"
else
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${PKGS[@]}"
  apt-get build-dep -y -qq povray
  echo "$want" > "$stamp"
fi
