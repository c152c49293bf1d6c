#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every source file of LocoStudio states its licence in one SPDX line.
#
#   tools/spdx-headers.sh [TREE]          add the line where it is missing
#   tools/spdx-headers.sh --check [TREE]  name the files without it; exit 1 if any
#
# Source files: C++ sources and headers, CMake files, shell and Python
# scripts, the CI script and the completion script. Data (robots, gaits, corpora, images)
# and prose are covered by LICENSE and packaging/copyright and carry none.
set -euo pipefail

readonly line_text="SPDX-License-Identifier: GPL-3.0-or-later"
check=false
if [[ ${1:-} == --check ]]; then
  check=true
  shift
fi
tree=${1:-"$(dirname "$0")/.."}
cd "$tree"

# The files, one per line, relative to the tree; build trees and fuzz corpora left out.
sources() {
  find . \( -name '.git' -o -name 'build*' -o -name 'corpus' \) -prune -o -type f \
    \( -name '*.cpp' -o -name '*.h' -o -name '*.cmake' -o -name '*.sh' -o -name '*.py' -o -name 'CMakeLists.txt' \
       -o -path './.ci/run' -o -name '*.bash-completion' \) -print | sed 's|^\./||' | LC_ALL=C sort
}

missing=0
while IFS= read -r file; do
  # The line belongs in the first three (after a shebang or a first comment line).
  if head -n 3 "$file" | grep -q "SPDX-License-Identifier:"; then
    continue
  fi
  missing=$((missing + 1))
  if $check; then
    echo "$file:1:1: no '$line_text' line" >&2
    continue
  fi
  case "$file" in
    *.cpp | *.h) comment="// $line_text" ;;
    *) comment="# $line_text" ;;
  esac
  if head -n 1 "$file" | grep -q '^#!'; then
    sed -i "1a $comment" "$file"
  else
    sed -i "1i $comment" "$file"
  fi
done < <(sources)

if $check; then
  ((missing == 0)) || { echo "$missing source files do not state their licence (tools/spdx-headers.sh adds it)" >&2; exit 1; }
elif ((missing > 0)); then
  echo "added the licence line to $missing files"
fi
