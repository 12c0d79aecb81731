#!/usr/bin/env python3
"""The map of the house, checked: every folder and source file of the
repository's code is named in doc/layout.md, so the one map cannot drift.

    scripts/check-layout.py [ROOT]     ROOT defaults to the repository
    scripts/check-layout.py --self-test

Exit 0 when every file is on the map, 1 with one line per missing one, 2 on
misuse. What is checked:
  - each folder of harness/src appears as `harness/src/FOLDER/`, and each of
    its modules (X.cpp, X.hpp) is named in that folder's block of the map
    (from its `harness/src/FOLDER/` line to the next folder's);
  - each file of the other code folders (MAPPED) is named, by its name or its
    stem, somewhere in the map.
clusterlib/src is mapped file by file in doc/algorithm.md ("Where it is"),
which this script checks too.
"""
import os
import re
import shutil
import sys
import tempfile

# Folders whose files the map must name (not recursively: corpus/ and
# package/ are named as folders).
MAPPED = ["harness/tests", "harness/fuzz", "clusterlib/tests", "bench", "python/clusterlab", "python/src",
          "python/tests", "python/examples", "scripts", "cmake", "common"]
SOURCE = (".cpp", ".hpp", ".c", ".h", ".py", ".sh", ".cmake", ".sbatch", ".supp", ".dict")
NOT_MAPPED = {"CMakeLists.txt"}


def words(text):
    return {w.strip(".") for w in re.findall(r"[A-Za-z0-9_.+-]+", text)}


def stem(name):
    return name.split(".", 1)[0]


def named(name, vocabulary):
    return name in vocabulary or stem(name) in vocabulary


def folder_blocks(text):
    """harness/src FOLDER -> the map's text about it."""
    blocks = {}
    current = None
    for line in text.splitlines():
        m = re.match(r"\s*harness/src/(\w+)/", line)
        if m:
            current = m.group(1)
            blocks.setdefault(current, "")
        elif line.startswith("```") or (line.strip() == "" and current is not None):
            current = None
        if current is not None:
            blocks[current] += line + "\n"
    return blocks


def check(root):
    problems = []
    layout_path = os.path.join(root, "doc", "layout.md")
    with open(layout_path, encoding="utf-8") as f:
        layout = f.read()
    vocabulary = words(layout)
    blocks = folder_blocks(layout)

    src = os.path.join(root, "harness", "src")
    for folder in sorted(os.listdir(src)):
        if not os.path.isdir(os.path.join(src, folder)):
            continue
        if folder not in blocks:
            problems.append(f"harness/src/{folder}/: not on the map (doc/layout.md has no 'harness/src/{folder}/' line)")
            continue
        block = words(blocks[folder])
        for name in sorted(os.listdir(os.path.join(src, folder))):
            if name.endswith(SOURCE) and not named(name, block):
                problems.append(f"harness/src/{folder}/{name}: not on the map (doc/layout.md, harness/src/{folder}/)")

    for folder in MAPPED:
        path = os.path.join(root, folder)
        if not os.path.isdir(path):
            problems.append(f"{folder}/: on the checker's list but not in the repository")
            continue
        for name in sorted(os.listdir(path)):
            full = os.path.join(path, name)
            if name in NOT_MAPPED or name.startswith("."):
                continue
            if os.path.isdir(full):
                if name not in vocabulary and name + "/" not in layout:
                    problems.append(f"{folder}/{name}/: not on the map (doc/layout.md)")
            elif name.endswith(SOURCE) and not named(name, vocabulary):
                problems.append(f"{folder}/{name}: not on the map (doc/layout.md)")

    algorithm_path = os.path.join(root, "doc", "algorithm.md")
    with open(algorithm_path, encoding="utf-8") as f:
        table = "\n".join(line for line in f if line.startswith("| `"))
    for name in sorted(os.listdir(os.path.join(root, "clusterlib", "src"))):
        if name.endswith(SOURCE) and f"`{name}`" not in table:
            problems.append(f"clusterlib/src/{name}: not in doc/algorithm.md's table of files")
    return problems


def self_test():
    """A file, a folder and a library file left off the map, each in a scratch copy."""
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, ".."))
    failures = []
    if check(root):
        failures.append("the real tree does not pass")
    cases = [
        ("harness/src/trace/shadow_rays.cpp", "harness/src/trace/shadow_rays.cpp: not on the map"),
        ("harness/src/lighting/lights.hpp", "harness/src/lighting/: not on the map"),
        ("harness/tests/test_lights.cpp", "harness/tests/test_lights.cpp: not on the map"),
        ("scripts/one-off.sh", "scripts/one-off.sh: not on the map"),
        ("clusterlib/src/new_split.cpp", "clusterlib/src/new_split.cpp: not in doc/algorithm.md"),
    ]
    for path, expected in cases:
        scratch = tempfile.mkdtemp()
        try:
            for part in ["doc", "harness/src", "clusterlib/src"] + MAPPED:
                source = os.path.join(root, part)
                shutil.copytree(source, os.path.join(scratch, part),
                                ignore=shutil.ignore_patterns("corpus", "__pycache__"))
            target = os.path.join(scratch, path)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(target, "w", encoding="utf-8") as f:
                f.write("// not on the map\n")
            found = check(scratch)
            if not any(expected in p for p in found):
                failures.append(f"{path}: expected '{expected}', got {found}")
        finally:
            shutil.rmtree(scratch)
    for f in failures:
        print("check-layout self-test:", f)
    print("check-layout self-test:", "failed" if failures else f"every unlisted file caught ({len(cases)} cases)")
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    root = argv[1] if len(argv) == 2 else os.path.join(here, "..")
    problems = check(root)
    for p in problems:
        print("check-layout:", p)
    if not problems:
        print("check-layout: every folder and source file is on the map (doc/layout.md)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
