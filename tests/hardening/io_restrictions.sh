#!/usr/bin/env bash
# File: tests/hardening/io_restrictions.sh
# povray-qmap enforces POV-Ray's I/O restrictions as povray.conf sets them.
# Debian's /etc/povray/3.7/povray.conf is "restricted": read in the include
# directory, the examples, /etc/povray, $HOME and /tmp; write only in /tmp and
# the working directory (not its subdirectories). Each scene below must get the
# verdict the file asks for, and a refused write must not create its file.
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

status=0
check() {  # scene expected
  local a b; a=$(verdict "$stock" "$1"); b=$(verdict "$patched" "$1")
  printf '%-16s %-10s %-10s %s\n' "$1" "$a" "$b" "$2"
  if [ "$b" != "$2" ]; then
    echo "io_restrictions: $1: povray-qmap says $b, povray.conf asks for $2 (log: $work/$1.$(basename "$patched").log)" >&2
    status=1
  elif [ "$2" = refused ] && ! grep -q "is not permitted" "$1.$(basename "$patched").log"; then
    echo "io_restrictions: $1: refused without POV-Ray's 'is not permitted' message" >&2
    status=1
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

# A user povray.conf cannot relax the system's: "none" is ignored, with a message.
printf '[File I/O Security]\nnone\n[Permitted Paths]\nread+write* = /\n' > "$HOME/.povray/3.7/povray.conf"
printf '%s\n' "user povray.conf asking for 'none':"
check write_outside refused
grep -q "less restrictive than" "write_outside.$(basename "$patched").log" ||
  { echo "io_restrictions: no message about the weaker user setting" >&2; status=1; }
rm -f "$HOME/.povray/3.7/povray.conf"
exit $status
