#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every source file of LocoStudio states its licence in one SPDX line.

  tools/spdx_headers.py          add the line where it is missing
  tools/spdx_headers.py --check  list files without it; exit 1 if any

Source files are the C++ sources and headers, the CMake files, and the
shell and Python scripts. Data (robots, gaits, corpora, images) and prose
are covered by LICENSE and packaging/copyright and carry no header.
"""
import os
import sys

LICENCE = "GPL-3.0-or-later"
TAG = "SPDX-License-Identifier: "
SKIP_DIRS = {".git", "build", "corpus"}
SLASH_COMMENT = {".cpp", ".h"}
HASH_COMMENT = {".cmake", ".sh", ".py"}
HASH_NAMES = {"CMakeLists.txt", "run", "loco.bash-completion"}


def comment_style(path):
    name = os.path.basename(path)
    ext = os.path.splitext(name)[1]
    if ext in SLASH_COMMENT:
        return "//"
    if ext in HASH_COMMENT or name in HASH_NAMES:
        if name == "run" and os.path.basename(os.path.dirname(path)) != ".ci":
            return None
        return "#"
    return None


def source_files(root):
    for directory, subdirs, names in os.walk(root):
        subdirs[:] = sorted(d for d in subdirs if d not in SKIP_DIRS and not d.startswith("build"))
        for name in sorted(names):
            path = os.path.join(directory, name)
            style = comment_style(path)
            if style:
                yield path, style


def has_header(lines):
    # The line belongs in the first three (after a shebang or a first comment line).
    return any(TAG in line for line in lines[:3])


def add_header(path, style, lines):
    header = f"{style} {TAG}{LICENCE}\n"
    at = 1 if lines and lines[0].startswith("#!") else 0
    lines.insert(at, header)
    with open(path, "w", encoding="utf-8") as out:
        out.writelines(lines)


def main():
    check = "--check" in sys.argv[1:]
    roots = [a for a in sys.argv[1:] if a != "--check"]
    root = roots[0] if roots else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    missing = []
    for path, style in source_files(root):
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
        if has_header(lines):
            continue
        missing.append(os.path.relpath(path, root))
        if not check:
            add_header(path, style, lines)
    if check and missing:
        for path in missing:
            print(f"{path}:1:1: no '{TAG}{LICENCE}' line", file=sys.stderr)
        return 1
    if not check and missing:
        print(f"added the licence line to {len(missing)} files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
