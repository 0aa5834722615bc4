#!/bin/bash
# check-layers.sh — fails when a file of src/ includes a header of a higher layer.
#
# The layers and their folders are read from ERGO_LAYERS in CMakeLists.txt
# (lowest first). A file may include headers of its own layer and of the
# layers below it; an include of a higher layer is a violation, printed as
#   src/core/interp.cpp:12: core includes vm/vm.hpp (layer vm)
# Usage: tests/check-layers.sh [source root]   (default: the checkout)
set -u
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cmake_file="$root/CMakeLists.txt"

declare -A layer_of_folder layer_rank
rank=0
while read -r name folders; do
  layer_rank[$name]=$rank
  for f in $folders; do layer_of_folder[$f]=$name; done
  rank=$((rank + 1))
done < <(sed -n '/^set(ERGO_LAYERS/,/^)/p' "$cmake_file" | grep -o '"[a-z]*:[a-z ]*"' | tr -d '"' | tr ':' ' ')

if [ "$rank" -eq 0 ]; then
  echo "check-layers: no ERGO_LAYERS in $cmake_file" >&2
  exit 2
fi

violations=0
checked=0
while IFS= read -r file; do
  rel="${file#"$root"/src/}"
  folder="${rel%%/*}"
  from="${layer_of_folder[$folder]:-}"
  if [ -z "$from" ]; then
    echo "check-layers: src/$rel is in no layer (add its folder to ERGO_LAYERS)"
    violations=$((violations + 1))
    continue
  fi
  checked=$((checked + 1))
  while IFS=: read -r line inc; do
    target="${inc%%/*}"
    to="${layer_of_folder[$target]:-}"
    [ -z "$to" ] && continue
    if [ "${layer_rank[$to]}" -gt "${layer_rank[$from]}" ]; then
      echo "src/$rel:$line: $from includes $inc (layer $to)"
      violations=$((violations + 1))
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" | sed 's/^\([0-9]*\):[^"]*"\([^"]*\)".*/\1:\2/')
done < <(find "$root/src" -name '*.cpp' -o -name '*.hpp' -o -name '*.h' | sort)

if [ "$violations" -gt 0 ]; then
  echo "check-layers: $violations include(s) run up the layers ($checked files checked)"
  exit 1
fi
echo "check-layers: $checked files, every include runs down the layers"
