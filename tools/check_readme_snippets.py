#!/usr/bin/env python3
"""Every ```cpp block of README.md must be a run of consecutive lines of a C++ file under tests/
(which CI compiles and runs), so a README snippet cannot drift from code that builds.

usage: check_readme_snippets.py [REPO_ROOT]
"""
import pathlib
import re
import sys


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    readme = (root / "README.md").read_text()
    blocks = re.findall(r"```cpp\n(.*?)```", readme, flags=re.S)
    sources = {p: p.read_text().splitlines() for p in (root / "tests").rglob("*.cpp")}
    failures = 0
    for i, block in enumerate(blocks, 1):
        lines = block.rstrip("\n").splitlines()
        found = None
        for path, text in sources.items():
            for start in range(len(text) - len(lines) + 1):
                if text[start:start + len(lines)] == lines:
                    found = f"{path.relative_to(root)}:{start + 1}"
                    break
            if found:
                break
        if found:
            print(f"README cpp block {i}: {found}")
        else:
            failures += 1
            print(f"README cpp block {i} (starting {lines[0].strip()!r}) is in no test file")
    if not blocks:
        print("README has no cpp blocks")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
