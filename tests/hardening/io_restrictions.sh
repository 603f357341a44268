#!/usr/bin/env bash
# File: tests/hardening/io_restrictions.sh
# POV-Ray's I/O restrictions (Debian's /etc/povray/3.7/povray.conf: "restricted",
# read+write only in /tmp and ., read in the include dir, /etc/povray and $HOME)
# apply to povray-qmap exactly as to the stock binary: each scene below must get
# the same verdict (allowed or refused) from both, and a refused write must not
# create its file. The patch's one intended difference: povray-qmap may read the
# project's include_files directory.
#
# Finding (2026-12): POV-Ray 3.7.0.10 enforces none of these restrictions, stock
# or patched: UnixOptionsProcessor::parse_conf_file (vfe/unix/unixoptions.cpp,
# line 829) searches the [File I/O Security] setting with `line != label`
# instead of `==`, so every setting reads as "unset" (the [Shellout Security]
# loop below it has `==`). This test reports the state and checks parity; with
# QMAP_REQUIRE_IO_RESTRICTED=1 it instead requires povray-qmap to refuse (for a
# build with a fix of that line).
# Usage: io_restrictions.sh STOCK_POVRAY QMAP_POVRAY INCLUDE_DIR WORKDIR
set -uo pipefail
stock=$1 patched=$2 include_dir=$3 work=$4
conf=/etc/povray/3.7/povray.conf
mkdir -p "$work/run"
cd "$work/run" || exit 1
export HOME="$work/run"   # %HOME% is a read path: keep it to this directory

# A directory outside every permitted path: not under /tmp, $HOME, the cwd.
outside=
for d in /var/tmp /dev/shm "$work/.." /srv /opt; do
  d=$(cd "$d" 2>/dev/null && pwd -P) || continue
  case "$d/" in /tmp/*|"$HOME"/*|"$PWD"/*|/etc/povray/*|/usr/share/povray-3.7/*) continue ;; esac
  [ -w "$d" ] && { outside=$d; break; }
done
[ -n "$outside" ] || { echo "io_restrictions: no writable directory outside the permitted paths; skipped"; exit 0; }
target=$outside/qmap_io_restrictions_$$.txt
secret=$outside/qmap_io_secret_$$.txt
echo '"SECRET"' > "$secret"
image=$outside/qmap_io_restrictions_$$.png
trap 'rm -f "$target" "$secret" "$image"' EXIT

scene() {  # name, body
  printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n%s\ncamera { location -3*z look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' "$2" > "$1.pov"
}
scene write_outside "#fopen F \"$target\" write #write (F, \"x\\n\") #fclose F"
scene read_outside  "#fopen F \"$secret\" read #read (F, S) #fclose F"
scene write_cwd     "#fopen F \"permitted.txt\" write #write (F, \"x\\n\") #fclose F"
scene read_qmap_inc "#fopen F \"$include_dir/qmap.inc\" read #fclose F"
scene qmap_include  "#include \"qmap.inc\""
scene output_outside ""

verdict() {  # binary scene [extra args] -> allowed | refused
  rm -f "$target" "$image"
  local args=(+I"$2".pov -D -V +W8 +H8 +Oout.png)
  [ "$2" = output_outside ] && args=(+I"$2".pov -D -V +W8 +H8 +O"$image")
  if "$1" "${args[@]}" > "$2.$(basename "$1").log" 2>&1; then
    if [ "$2" = write_outside ] || [ "$2" = output_outside ]; then
      [ -e "$target" ] || [ -e "$image" ] && echo allowed || echo refused
    else
      echo allowed
    fi
  else
    [ -e "$target" ] || [ -e "$image" ] && echo "refused-but-written" || echo refused
  fi
}

status=0
printf '%-16s %-10s %-10s\n' scene stock povray-qmap
for s in write_outside read_outside output_outside write_cwd read_qmap_inc qmap_include; do
  a=$(verdict "$stock" $s); b=$(verdict "$patched" $s)
  printf '%-16s %-10s %-10s\n' $s "$a" "$b"
  case $s in
    read_qmap_inc|qmap_include)   # the patch makes include_files readable and searched
      [ "$b" = allowed ] || { echo "io_restrictions: povray-qmap cannot read $include_dir" >&2; status=1; } ;;
    write_cwd)
      [ "$a" = allowed ] && [ "$b" = allowed ] || { echo "io_restrictions: '.' must stay writable" >&2; status=1; } ;;
    *)
      [ "$b" != refused-but-written ] || status=1
      if [ "${QMAP_REQUIRE_IO_RESTRICTED:-0}" = 1 ]; then   # a povray-qmap with the conf fix
        [ "$b" = refused ] || { echo "io_restrictions: $s must be refused" >&2; status=1; }
      else
        [ "$a" = "$b" ] || { echo "io_restrictions: $s: povray-qmap ($b) differs from stock ($a)" >&2; status=1; }
      fi ;;
  esac
done
if grep -qE '^[[:space:]]*restricted' "$conf" 2>/dev/null && [ "$(verdict "$stock" write_outside)" = allowed ]; then
  echo "io_restrictions: NOTE $conf says 'restricted', but neither binary enforces it" \
       "(POV-Ray 3.7.0.10 vfe/unix/unixoptions.cpp:829 compares with != ; see tests/hardening/README.md)"
fi
exit $status
