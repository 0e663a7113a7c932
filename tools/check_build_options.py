#!/usr/bin/env python3
"""Fails when a build option or a target of the CMake files is missing from docs/install.md.

Every `option(ROGUE_...)` and `set(ROGUE_... CACHE ...)` of a CMakeLists.txt must have a row in
the "Build options" table of docs/install.md whose default says what the option() says (ON, OFF,
or "top level" for ${ROGUE_IS_TOP_LEVEL}); every `add_library(rogue::X ALIAS ...)` a row in the
"Targets" table. (ctest build_options_doc.)

Usage: check_build_options.py [REPO]   (default: this script's repository)
"""
import pathlib
import re
import sys

OPTION = re.compile(r'^\s*option\(\s*(ROGUE_\w+)\s+"[^"]*"\s*([^)\s]*)\s*\)', re.M)
CACHE = re.compile(r'^\s*set\(\s*(ROGUE_\w+)\s+.*\bCACHE\b', re.M)
ALIAS = re.compile(r'add_library\(\s*(rogue::\w+)\s+ALIAS\b')
ROW = re.compile(r'^\|\s*`([^`]+)`\s*\|([^|]*)\|', re.M)


def main():
    repo = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1])
    cmake_files = [p for p in sorted(repo.rglob("CMakeLists.txt"))
                   if not any(part.startswith(("build", ".")) for part in p.relative_to(repo).parts)]
    options, targets = {}, set()
    for path in cmake_files:
        text = path.read_text(encoding="utf-8")
        for name, default in OPTION.findall(text):
            options.setdefault(name, (default or "OFF", path.relative_to(repo)))
        for name in CACHE.findall(text):
            options.setdefault(name, (None, path.relative_to(repo)))
        targets.update(ALIAS.findall(text))
    doc = (repo / "docs" / "install.md").read_text(encoding="utf-8")
    rows = {name: cell.strip() for name, cell in ROW.findall(doc)}
    problems = []
    for name, (default, where) in sorted(options.items()):
        if name not in rows:
            problems.append(f"docs/install.md: no row for the build option {name} ({where})")
            continue
        want = "top level" if default == "${ROGUE_IS_TOP_LEVEL}" else default
        if want and want not in rows[name]:
            problems.append(f"docs/install.md: {name} defaults to {default} in {where}, "
                            f"the table says '{rows[name]}'")
    for target in sorted(targets):
        if target not in rows:
            problems.append(f"docs/install.md: no row for the target {target}")
    for p in problems:
        print(p, file=sys.stderr)
    print(f"check_build_options: {len(options)} options, {len(targets)} targets, "
          f"{len(problems)} undocumented")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
