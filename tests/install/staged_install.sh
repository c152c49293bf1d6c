#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# staged_install.sh BUILD STAGE: `cmake --install BUILD --prefix STAGE`, then
# checks the installed files with the tools a distribution would use.
set -euo pipefail
build=$1
stage=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
# In a sanitizer build the installed programs are instrumented; this test is
# about the layout, and Qt's one-off allocations at exit are not its business.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

rm -rf "$stage"
cmake --install "$build" --prefix "$stage" > "$stage.log" 2>&1 || { cat "$stage.log"; fail "cmake --install"; }
share=$stage/share
id=org.locostudio.LocoStudio

for f in bin/loco bin/locostudio bin/loco-robotd \
         share/locostudio/robots/snake5.grid share/locostudio/experiments/thesis-4.3.2-snake5-pso-fepso.json \
         share/applications/$id.desktop share/metainfo/$id.metainfo.xml share/mime/packages/$id.xml \
         share/icons/hicolor/scalable/apps/$id.svg share/icons/hicolor/48x48/apps/$id.png \
         share/icons/hicolor/256x256/apps/$id.png share/man/man1/loco.1 share/man/man1/locostudio.1 \
         share/man/man1/loco-robotd.1 share/bash-completion/completions/loco share/doc/locostudio/README.md \
         share/doc/locostudio/guide/user-guide.en.md share/doc/locostudio/copyright; do
  [[ -e $stage/$f ]] || fail "not installed: $f"
done

# The installed programs, on the installed robots.
"$stage/bin/loco" validate "$share"/locostudio/robots/*.grid > /dev/null || fail "installed loco validate"
version=$("$stage/bin/loco" --version)
[[ $version == "loco "* ]] || fail "loco --version: $version"
studio=$("$stage/bin/locostudio" --version 2>/dev/null)
[[ $studio == "LocoStudio ${version#loco }" ]] || fail "locostudio --version says '$studio', loco says '$version'"

# Desktop integration, as distributions check it.
desktop-file-validate "$share/applications/$id.desktop" || fail "desktop-file-validate"
appstreamcli validate --no-net --pedantic "$share/metainfo/$id.metainfo.xml" || fail "appstreamcli validate"
grep -q "version=\"${version#loco }\"" "$share/metainfo/$id.metainfo.xml" || fail "metainfo release is not ${version#loco }"
grep -q "<project_license>GPL-3.0-or-later</project_license>" "$share/metainfo/$id.metainfo.xml" \
  || fail "metainfo declares no project licence"
# The copyright file is Debian's machine-readable format and names the licence.
head -1 "$share/doc/locostudio/copyright" | grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" \
  || fail "copyright is not in Debian's machine-readable format"
grep -q "^License: GPL-3+" "$share/doc/locostudio/copyright" || fail "copyright names no GPL-3+ licence"
update-mime-database "$share/mime" || fail "update-mime-database"
grep -q "application/x-locostudio-robot" "$share/mime/globs2" || fail "no .grid MIME type"
file_png=$(head -c 8 "$share/icons/hicolor/48x48/apps/$id.png" | od -An -tx1 | tr -d ' \n')
[[ $file_png == 89504e470d0a1a0a ]] || fail "48×48 icon is not a PNG"

# Man pages: generated from the programs' help, so they name every verb.
for verb in validate optimize experiment export push; do
  grep -q "$verb" "$share/man/man1/loco.1" || fail "loco.1 does not mention $verb"
done
MANPATH=$share/man man -w loco > /dev/null || fail "man -w loco"

# Completion: verbs, and a verb's options, from the installed loco.
completions=$(PATH="$stage/bin:$PATH" bash -c "source '$share/bash-completion/completions/loco'
  COMP_WORDS=(loco ex); COMP_CWORD=1; _loco; echo \${COMPREPLY[*]}
  COMP_WORDS=(loco optimize --popu); COMP_CWORD=2; _loco; echo \${COMPREPLY[*]}")
[[ $completions == *"experiment export"* ]] || fail "completion of 'loco ex': $completions"
[[ $completions == *"--population"* ]] || fail "completion of 'loco optimize --popu': $completions"
echo "staged install in $stage: all checks passed"
