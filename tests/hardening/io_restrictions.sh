#!/usr/bin/env bash
# File: tests/hardening/io_restrictions.sh
# povray-qmap enforces POV-Ray's I/O restrictions as povray.conf sets them.
# Debian's /etc/povray/3.7/povray.conf is "restricted": read in the include
# directory, the examples, /etc/povray, $HOME and /tmp; write only in /tmp and
# the working directory (not its subdirectories). Each scene below must get the
# verdict the file asks for, and a refused write must not create its file. A refusal names
# the file, why, and the two remedies (pov_patch/unix-io-refusal-message.patch), and the
# directory of the +I scene is readable and writable (not its subdirectories), as is the
# directory of an .ini file named on the command line (pov_patch/unix-io-command-line-ini.patch).
#
# Stock POV-Ray 3.7.0.10 enforces none of it (five bugs in its Unix front end,
# fixed in pov_patch/unix-io-restrictions.patch); its verdicts are printed
# beside povray-qmap's for comparison, and only required where both binaries
# must allow (the scenes a permitted render needs).
#
# Usage: io_restrictions.sh STOCK_POVRAY QMAP_POVRAY INCLUDE_DIR WORKDIR
# Needs Debian's povray.conf with "restricted" (otherwise: skipped, exit 0).
set -uo pipefail
stock=$1 patched=$2 include_dir=$3 work=$4
conf=/etc/povray/3.7/povray.conf
if ! grep -qE '^[[:space:]]*restricted' "$conf" 2>/dev/null; then
  echo "io_restrictions: $conf does not say 'restricted'; skipped"
  exit 0
fi
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd -P)
# HOME and "." must lie outside /tmp, which the file makes writable throughout
# (a clone under /tmp would otherwise permit every write below): the work
# directory, or a fresh directory in /var/tmp or /dev/shm.
base= made=
case "$work/" in
  /tmp/*) for d in /var/tmp /dev/shm; do
            [ -d "$d" ] && [ -w "$d" ] || continue
            case "$(cd "$d" && pwd -P)/" in /tmp/*) continue ;; esac
            made=$(mktemp -d "$d/qmap_io_home.XXXXXX") && { base=$made; break; }
          done ;;
  *) base=$work ;;
esac
[ -n "$base" ] || { echo "io_restrictions: no directory outside /tmp for HOME; skipped"; exit 0; }
export HOME="$base/home"           # %HOME%: readable, not writable
cwd="$HOME/cwd"                    # "." : writable, its subdirectories not
mkdir -p "$cwd/sub" "$HOME/data" "$HOME/.povray/3.7"
HOME=$(cd "$HOME" && pwd -P) cwd=$(cd "$cwd" && pwd -P)
cd "$cwd" || exit 1
echo '"HOME DATA"' > "$HOME/data/home.txt"

# A directory outside every permitted path: not under /tmp, $HOME, the cwd.
outside=
for d in /var/tmp /dev/shm "$work/.." /srv /opt; do
  d=$(cd "$d" 2>/dev/null && pwd -P) || continue
  case "$d/" in /tmp/*|"$HOME"/*|"$cwd"/*|/etc/povray/*|/usr/share/povray-3.7/*) continue ;; esac
  [ -w "$d" ] && { outside=$d; break; }
done
[ -n "$outside" ] || { echo "io_restrictions: no writable directory outside the permitted paths; skipped"; exit 0; }
tag=qmap_io_$$
target=$outside/$tag.txt
secret=$outside/${tag}_secret.txt
image=$outside/$tag.png
tmpdir=$(mktemp -d /tmp/qmap_io.XXXXXX)
mkdir -p "$tmpdir/a/b"
echo '"SECRET"' > "$secret"
ln -s "$secret" "$cwd/link_to_secret.txt"
ln -s cycle_b "$cwd/cycle_a"; ln -s cycle_a "$cwd/cycle_b"   # a symlink cycle
trap 'cp "$cwd"/*.log "$work"/ 2>/dev/null; rm -rf "$target" "$secret" "$image" "$tmpdir" ${made:+"$made"}' EXIT
# ../ that climbs out of /tmp through directories that exist (a real path)
escape="$tmpdir/a/b/../../../..$outside/$tag.txt"

scene() {  # name, body
  printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n%s\ncamera { location -3*z look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' "$2" > "$1.pov"
}
writes() { echo "#fopen F \"$1\" write #write (F, \"x\\n\") #fclose F"; }
reads() { echo "#fopen F \"$1\" read #read (F, S) #fclose F"; }
scene write_outside  "$(writes "$target")"
scene escape_dotdot  "$(writes "$escape")"
scene read_outside   "$(reads "$secret")"
scene read_symlink   "$(reads link_to_secret.txt)"
scene write_home     "$(writes "$HOME/data/new.txt")"
scene write_cwd_sub  "$(writes sub/new.txt)"
scene output_outside ""
scene write_cycle    "$(writes cycle_a/new.txt)"   # 3.7.0.10's symlink loop never ended here
scene write_cwd      "$(writes permitted.txt)"
scene write_tmp      "$(writes "$tmpdir/permitted.txt")"
scene read_home      "$(reads "$HOME/data/home.txt")"
scene read_qmap_inc  "#fopen F \"$include_dir/qmap.inc\" read #fclose F"
scene qmap_include   "#include \"qmap.inc\""
scene std_include    "#include \"colors.inc\""
scene text_font      "text { ttf \"timrom.ttf\" \"Q\" 0.1, 0 pigment { rgb 1 } }"

# The file a scene would create, if any.
created() {
  case $1 in
    write_outside|escape_dotdot) echo "$target" ;;
    write_home) echo "$HOME/data/new.txt" ;;
    write_cwd_sub) echo "$cwd/sub/new.txt" ;;
    output_outside) echo "$image" ;;
  esac
}

verdict() {  # binary scene -> allowed | refused | refused-but-written
  local file; file=$(created "$2")
  [ -n "$file" ] && rm -f "$file"
  local args=(+I"$2".pov -D -V +W8 +H8 +Oout.png)
  [ "$2" = output_outside ] && args=(+I"$2".pov -D -V +W8 +H8 +O"$image")
  local log="$2.$(basename "$1").log"
  timeout 120 "$1" "${args[@]}" > "$log" 2>&1
  local rc=$?
  if [ $rc -eq 124 ]; then echo hang; return; fi
  if [ $rc -eq 0 ]; then
    if [ -n "$file" ] && [ ! -e "$file" ]; then echo refused; else echo allowed; fi
  else
    if [ -n "$file" ] && [ -e "$file" ]; then echo refused-but-written; else echo refused; fi
  fi
}

# A refusal names the file and why, and gives both remedies (a permitted place, +O for the
# image; a line for the user povray.conf); never "Unknown error code".
refusal() {  # scene log
  local log=$2 why=""
  grep -q "^povray-qmap: \(writing\|reading\) '[^']*' is not permitted.*: .* is not among the paths where the I/O restrictions of [^ ]*povray.conf permit" "$log" ||
    why="no 'writing|reading FILE is not permitted: DIR is not among the paths ... of povray.conf'"
  grep -q "^povray-qmap: remedy 1: \(write it where writing is permitted: .*+O/tmp/NAME.png\|copy the file where reading is permitted: \)" "$log" ||
    why="$why; no remedy 1 (a permitted place, +O)"
  grep -q "^    read\(+write\)\?\* = \"/" "$log" && grep -q "section of $HOME/.povray/3.7/povray.conf" "$log" ||
    why="$why; no remedy 2 (a line for $HOME/.povray/3.7/povray.conf)"
  grep -q "Unknown error code" "$log" && why="$why; 'Unknown error code'"
  if [ -n "$why" ]; then
    echo "io_restrictions: $1: refused without the friendly message:${why#;} (log: $work/$log)" >&2
    status=1
  fi
}

status=0
check() {  # scene expected
  local a b; a=$(verdict "$stock" "$1"); b=$(verdict "$patched" "$1")
  printf '%-16s %-10s %-10s %s\n' "$1" "$a" "$b" "$2"
  if [ "$b" != "$2" ]; then
    echo "io_restrictions: $1: povray-qmap says $b, povray.conf asks for $2 (log: $work/$1.$(basename "$patched").log)" >&2
    status=1
  elif [ "$2" = refused ]; then
    refusal "$1" "$1.$(basename "$patched").log"
  fi
  # stock has no qmap.inc on its library path
  if [ "$2" = allowed ] && [ "$a" != allowed ] && [ "$1" != qmap_include ]; then
    echo "io_restrictions: $1: stock povray refuses a permitted scene ($a)" >&2
    status=1
  fi
}

printf '%-16s %-10s %-10s %s\n' scene stock povray-qmap "povray.conf"
for s in write_outside escape_dotdot read_outside read_symlink write_home write_cwd_sub output_outside write_cycle; do
  check $s refused
done
for s in write_cwd write_tmp read_home read_qmap_inc qmap_include std_include text_font; do
  check $s allowed
done

# The directory of the +I scene is readable and writable (not its subdirectories), as "." is:
# a scene outside every permitted path, rendered from the working directory, reads its
# neighbour and writes its image (default name, beside it) and a file beside it.
scenedir=$outside/${tag}_scene
mkdir -p "$scenedir/sub"
trap 'cp "$cwd"/*.log "$work"/ 2>/dev/null; rm -rf "$target" "$secret" "$image" "$tmpdir" "$scenedir" ${made:+"$made"}' EXIT
echo '"NEIGHBOUR"' > "$scenedir/neighbour.txt"
printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#fopen F "%s/neighbour.txt" read #read (F, S) #fclose F\n#fopen G "%s/beside.txt" write #write (G, "x\\n") #fclose G\ncamera { location -3*z look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' "$scenedir" "$scenedir" > "$scenedir/beside.pov"
printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#fopen G "%s/sub/below.txt" write #write (G, "x\\n") #fclose G\ncamera { location -3*z look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' "$scenedir" > "$scenedir/below.pov"
timeout 120 "$patched" +I"$scenedir/beside.pov" -D -V +W8 +H8 > scene_dir.log 2>&1; rc=$?
printf '%-16s %-10s %-10s %s\n' scene_dir - "$([ $rc -eq 0 ] && [ -f "$scenedir/beside.png" ] && [ -f "$scenedir/beside.txt" ] && echo allowed || echo refused)" allowed
if [ $rc -ne 0 ] || [ ! -f "$scenedir/beside.png" ] || [ ! -f "$scenedir/beside.txt" ]; then
  echo "io_restrictions: the scene's own directory $scenedir is not readable and writable (exit $rc, log: $work/scene_dir.log)" >&2
  status=1
fi
timeout 120 "$patched" +I"$scenedir/below.pov" -D -V +W8 +H8 +O"$cwd/below.png" > scene_dir_sub.log 2>&1; rc=$?
printf '%-16s %-10s %-10s %s\n' scene_dir_sub - "$([ -e "$scenedir/sub/below.txt" ] && echo allowed || echo refused)" refused
if [ -e "$scenedir/sub/below.txt" ]; then
  echo "io_restrictions: a subdirectory of the scene's directory is writable" >&2
  status=1
else
  refusal scene_dir_sub scene_dir_sub.log
fi

# The directory of an .ini file named on the command line is readable and writable, as the
# scene's is (pov_patch/unix-io-command-line-ini.patch), and the scene it names with
# Input_File_Name is the +I scene: an .ini and its scene copied outside every permitted path,
# run from the working directory (unrelated; no user povray.conf), write the image. A file
# outside that directory, and one below it, are still refused.
inidir=$outside/${tag}_ini
farscene=$outside/${tag}_ini_scene
mkdir -p "$inidir/sub" "$farscene"
trap 'cp "$cwd"/*.log "$work"/ 2>/dev/null; rm -rf "$target" "$secret" "$image" "$tmpdir" "$scenedir" "$inidir" "$farscene" ${made:+"$made"}' EXIT
[ ! -e "$HOME/.povray/3.7/povray.conf" ] || { echo "io_restrictions: a user povray.conf exists before the .ini checks" >&2; status=1; }
echo '"NEIGHBOUR"' > "$inidir/neighbour.txt"
ini_scene() {  # file, body
  printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n%s\ncamera { location -3*z look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' "$2" > "$1"
}
ini_scene "$inidir/scene.pov" "$(reads "$inidir/neighbour.txt") $(writes "$inidir/beside.txt")"
ini_scene "$inidir/secret.pov" "$(reads "$secret")"
ini_scene "$inidir/below.pov" "$(writes "$inidir/sub/below.txt")"
ini_scene "$farscene/far.pov" ""
for n in scene secret below; do
  printf 'Input_File_Name=%s\nWidth=8\nHeight=8\nDisplay=Off\nVerbose=Off\n' "$inidir/$n.pov" > "$inidir/$n.ini"
done
# the shipped form (scenes/fig03_face.ini): Input_File_Name relative to the working directory,
# so the scene is given with +I
printf 'Input_File_Name=scene.pov\nOutput_File_Name=ini_plus_i.png\nWidth=8\nHeight=8\nDisplay=Off\nVerbose=Off\n' > "$inidir/relative.ini"
# an .ini naming a scene in another directory: that directory is the scene's
printf 'Input_File_Name=%s\nWidth=8\nHeight=8\nDisplay=Off\nVerbose=Off\n' "$farscene/far.pov" > "$inidir/far.ini"
ini_check() {  # name expected file-that-allowed-writes -- arguments
  local name=$1 want=$2 file=$3; shift 4
  rm -f "$file"
  timeout 120 "$patched" "$@" > "$name.log" 2>&1; local rc=$? got
  if [ $rc -eq 0 ] && [ -f "$file" ]; then got=allowed; else got=refused; fi
  [ $rc -eq 124 ] && got=hang
  printf '%-16s %-10s %-10s %s\n' "$name" - "$got" "$want"
  if [ "$got" != "$want" ]; then
    echo "io_restrictions: $name: povray-qmap says $got (exit $rc), expected $want (log: $work/$name.log)" >&2
    status=1
  elif [ "$want" = refused ]; then
    refusal "$name" "$name.log"
  fi
}
ini_check ini_dir allowed "$inidir/scene.png" -- "$inidir/scene.ini"
[ -f "$inidir/beside.txt" ] || { echo "io_restrictions: ini_dir: the scene did not write beside its .ini" >&2; status=1; }
ini_check ini_plus_i allowed "$cwd/ini_plus_i.png" -- "$inidir/relative.ini" +I"$inidir/scene.pov"
ini_check ini_far_scene allowed "$farscene/far.png" -- "$inidir/far.ini"
ini_check ini_secret refused "$inidir/secret.png" -- "$inidir/secret.ini"
ini_check ini_dir_sub refused "$inidir/sub/below.txt" -- "$inidir/below.ini"
grep -q "reading '$secret' is not permitted" ini_secret.log ||
  { echo "io_restrictions: ini_secret: not refused for reading $secret (log: $work/ini_secret.log)" >&2; status=1; }

# A user povray.conf cannot relax the system's: "none" is ignored, with a message.
printf '[File I/O Security]\nnone\n[Permitted Paths]\nread+write* = /\n' > "$HOME/.povray/3.7/povray.conf"
printf '%s\n' "user povray.conf asking for 'none':"
check write_outside refused
grep -q "less restrictive than" "write_outside.$(basename "$patched").log" ||
  { echo "io_restrictions: no message about the weaker user setting" >&2; status=1; }
rm -f "$HOME/.povray/3.7/povray.conf"
exit $status
