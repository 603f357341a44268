#!/usr/bin/env bash
# File: tests/editors/editors_test.sh
# The editor files (editors/) are what scripts/gen-editor-support.py writes now, and they list
# every reserved word the patch series adds to reswords.cpp, found here independently (awk
# over the patches in pov_patch/series): Vim's after/syntax/pov.vim in a `syn keyword` line,
# emacs' pov-qmap.el as a string. With vim installed, each word of a .pov buffer gets a pov
# syntax group from the file (without it, squiggle or slab_set get none).
# Usage: editors_test.sh SOURCE_DIR WORK_DIR
set -uo pipefail
root=$1 work=$2
fail() { echo "editors_test: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"
python3 "$root/scripts/gen-editor-support.py" --check || fail "editors/ is out of date"
vimf=$root/editors/vim/after/syntax/pov.vim
el=$root/editors/emacs/pov-qmap.el
mapfile -t words < <(
  sed -e 's/#.*//' "$root/pov_patch/series" | awk 'NF {print $1}' | while read -r p; do
    awk '/^\+\+\+ /{r = ($2 ~ /reswords\.cpp$/); next} /^--- /{next}
         r && /^[+-][ \t]*\{[A-Z0-9_]+_TOKEN, *"[a-z_][a-z0-9_]*"\}/ {
           w = $0; sub(/^[^"]*"/, "", w); sub(/".*/, "", w); print substr($0, 1, 1), w }' \
      "$root/pov_patch/$p"
  done | awk '$1 == "-" {if (!($2 in seen)) gone[$2] = 1; next} {if (!($2 in seen)) {seen[$2] = 1; order[n++] = $2}}
              END {for (i = 0; i < n; i++) if (!(order[i] in gone)) print order[i]}')
[ ${#words[@]} -ge 20 ] || fail "only ${#words[@]} keywords found in pov_patch/ (expected qmap, squiggle, ...)"
for w in qmap squiggle slab_set marks gap; do
  printf '%s\n' "${words[@]}" | grep -qx "$w" || fail "the keyword list lacks $w"
done
for w in "${words[@]}"; do
  grep -Eq "^syn keyword pov[A-Za-z]+ (.* )?$w( |$)" "$vimf" || fail "$vimf lacks the keyword $w"
  grep -q "\"$w\"" "$el" || fail "$el lacks the keyword $w"
done
if command -v vim > /dev/null; then
  printf '%s\n' "${words[@]}" QM_A_ALONE > "$work/words.pov"
  vim -Nu NONE -i NONE -es --cmd "set rtp+=$root/editors/vim/after" \
    -c 'filetype on' -c 'syntax on' -c "edit $work/words.pov" \
    -c "call writefile(map(range(1, line('\$')), {_, l -> getline(l) . ' ' . synIDattr(synIDtrans(synID(l, 1, 1)), 'name')}), '$work/groups.txt')" \
    -c 'qa!' < /dev/null > "$work/vim.log" 2>&1
  [ -s "$work/groups.txt" ] || fail "vim wrote no syntax groups ($(cat "$work/vim.log"))"
  if grep -Ev ' [A-Za-z]+$' "$work/groups.txt"; then
    fail "vim gives the words above no highlight group with $vimf"
  fi
  echo "editors_test: vim highlights all ${#words[@]} keywords and the constants"
fi
echo "editors_test: ${#words[@]} keywords, all in $vimf and $el"
