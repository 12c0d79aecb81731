#!/usr/bin/env python3
"""The harness's floor plan, checked: which folder of harness/src may include
which, where the third-party headers may appear, that no include runs back
up, and that every include the plan allows also links (CONTRIBUTING.md,
"Harness layout", is the table this script enforces).

    scripts/check-includes.py [SRC [CMAKELISTS]]
        SRC defaults to harness/src, CMAKELISTS to the CMakeLists.txt beside it
    scripts/check-includes.py --self-test

Exit 0 when every rule holds, 1 with one line per broken rule, 2 on misuse.
The rules:
  1. A file includes harness headers only from the folders its own folder may
     use (FOLDER_MAY_USE); nothing includes cli/.
  2. Embree's header (<embree3/...>) only in trace/; OpenImageIO only in
     report/images.cpp; CLI11 only in cli/; tinygltf only in
     scene/gltf_loader.cpp.
  3. Outside trace/, only EMBREE_SEEN_BY may see Embree's header even through
     other headers (the stages build the structures; everything else holds at
     most a device, whose header is free of Embree).
  4. No include runs back up: taking a module as X.hpp with its X.cpp, the
     graph "module A includes a header of module B" has no cycle.
  5. Link units are folders: harness/CMakeLists.txt declares each folder's
     library once, as `clusterlab_folder(NAME [CORE] USES folder...)`, which
     takes every .cpp of src/NAME; its USES are exactly the folders of NAME's
     row below (but NAME), so whatever a file may include, its library links.
     A CORE folder is built wherever harness/ is (benchmarks, scene tests,
     fuzzers, Python module; no Embree): it may use CORE folders only. cli/ is
     the command itself and declares no library.
"""
import os
import re
import shutil
import sys
import tempfile

# The layers, lowest first: each folder may use itself and those listed.
BELOW_REPORT = {"base", "scene", "cluster", "trace", "measure", "report"}
FOLDER_MAY_USE = {
    "base": {"base"},
    "scene": {"base", "scene"},
    "cluster": {"base", "scene", "cluster"},
    "trace": {"base", "scene", "cluster", "trace"},
    "measure": {"base", "scene", "cluster", "trace", "measure"},
    "report": BELOW_REPORT,
    "records": {"base", "scene", "cluster", "records"},
    "run": BELOW_REPORT | {"run"},
    "sweep": BELOW_REPORT | {"records", "sweep"},
    "tune": BELOW_REPORT | {"tune"},
    "compare": {"base", "compare"},
    "cli": BELOW_REPORT | {"run", "records", "sweep", "tune", "compare", "cli"},
}
# The folders built without Embree or OpenImageIO (the CORE libraries).
CORE = {"base", "scene", "cluster", "records", "compare"}
# Third-party headers and the only places that may include them: a folder
# ("trace/") or a file ("report/images.cpp").
EXTERNAL_ONLY_IN = {
    "embree3/": ["trace/"],
    "OpenImageIO/": ["report/images.cpp"],
    "CLI/": ["cli/"],
    "tiny_gltf.h": ["scene/gltf_loader.cpp"],
}
EMBREE_SEEN_BY = {"measure/stages.cpp"}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def sources(root):
    for folder, _, names in os.walk(root):
        for name in sorted(names):
            if name.endswith((".cpp", ".hpp")):
                path = os.path.join(folder, name)
                yield os.path.relpath(path, root).replace(os.sep, "/")


def includes(root, path):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        text = f.read()
    # Comments do not include anything.
    text = re.sub(r"//[^\n]*", "", text)
    return [(kind == '"', name) for kind, name in INCLUDE.findall(text)]


def folder_of(path):
    return path.split("/", 1)[0] if "/" in path else ""


def module_of(path):
    return path.rsplit(".", 1)[0]


FOLDER_CALL = re.compile(r"^\s*clusterlab_folder\(([^)]*)\)", re.M)


def declared_folders(cmakelists):
    """The clusterlab_folder(...) calls of a CMakeLists.txt: name -> (core, uses)."""
    with open(cmakelists, encoding="utf-8") as f:
        text = re.sub(r"#[^\n]*", "", f.read())
    declared = {}
    for call in FOLDER_CALL.findall(text):
        words = call.split()
        name, rest = words[0], words[1:]
        core = "CORE" in rest
        uses, keyword = set(), None
        for w in rest:
            if w in ("CORE", "USES", "LINKS", "EXCLUDE"):
                keyword = w
            elif keyword == "USES":
                uses.add(w)
        if name in declared:
            declared[name] = None  # reported as declared twice
        else:
            declared[name] = (core, uses)
    return declared


def check_link_units(cmakelists):
    problems = []
    declared = declared_folders(cmakelists)
    where = os.path.basename(os.path.dirname(os.path.abspath(cmakelists))) + "/CMakeLists.txt"
    for folder in sorted(FOLDER_MAY_USE):
        if folder == "cli":
            continue
        if folder not in declared:
            problems.append(f"{folder}/: no clusterlab_folder({folder} ...) in {where}: its files would link nowhere")
            continue
        if declared[folder] is None:
            problems.append(f"{folder}/: declared twice in {where}")
            continue
        core, uses = declared[folder]
        plan = FOLDER_MAY_USE[folder] - {folder}
        for missing in sorted(plan - uses):
            problems.append(f"clusterlab_{folder} does not link clusterlab_{missing}, "
                            f"but {folder}/ may include {missing}/: such an include would not link")
        for extra in sorted(uses - plan):
            problems.append(f"clusterlab_{folder} links clusterlab_{extra}, which {folder}/ may not use")
        if core != (folder in CORE):
            problems.append(f"clusterlab_{folder} is {'' if core else 'not '}CORE in {where}, "
                            f"the plan says it is {'' if folder in CORE else 'not '}")
        for used in sorted(uses):
            if core and used in declared and declared[used] and not declared[used][0]:
                problems.append(f"clusterlab_{folder} is CORE but uses clusterlab_{used}, which is built "
                                "only with the harness: it would not link without Embree")
    for folder in sorted(set(declared) - set(FOLDER_MAY_USE)):
        problems.append(f"clusterlab_folder({folder}) in {where} names no folder of the plan")
    return problems


def check(root, cmakelists=None):
    files = sorted(sources(root))
    local = set(files)
    graph = {f: includes(root, f) for f in files}
    problems = []
    for f in files:
        folder = folder_of(f)
        if folder not in FOLDER_MAY_USE:
            problems.append(f"{f}: not in a subsystem folder ({', '.join(sorted(FOLDER_MAY_USE))})")
            continue
        for quoted, name in graph[f]:
            if quoted and name in local:
                used = folder_of(name)
                if used not in FOLDER_MAY_USE[folder]:
                    problems.append(f"{f}: includes {name}, but {folder}/ may not use {used}/")
            elif quoted and "/" in name and folder_of(name) in FOLDER_MAY_USE:
                problems.append(f"{f}: includes {name}, which does not exist")
            for prefix, places in EXTERNAL_ONLY_IN.items():
                if name.startswith(prefix) and not any(f == p or (p.endswith("/") and f.startswith(p))
                                                       for p in places):
                    problems.append(f"{f}: includes <{name}>, allowed only in {', '.join(places)}")

    # Rule 3: who sees Embree's header through any chain of includes.
    seen = {}

    def sees_embree(f, stack=()):
        if f in seen:
            return seen[f]
        seen[f] = False  # a cycle is reported by rule 4
        result = any(name.startswith("embree3/") or (quoted and name in local and name not in stack
                                                     and sees_embree(name, stack + (f,)))
                     for quoted, name in graph[f])
        seen[f] = result
        return result

    for f in files:
        if not f.startswith("trace/") and f not in EMBREE_SEEN_BY and sees_embree(f):
            problems.append(f"{f}: sees Embree's header through its includes; "
                            "only trace/ and " + ", ".join(sorted(EMBREE_SEEN_BY)) + " may")

    # Rule 4: cycles between modules.
    edges = {}
    for f in files:
        for quoted, name in graph[f]:
            if quoted and name in local and module_of(name) != module_of(f):
                edges.setdefault(module_of(f), set()).add(module_of(name))
    state, path = {}, []

    def visit(m):
        state[m] = "open"
        path.append(m)
        for n in sorted(edges.get(m, ())):
            if state.get(n) == "open":
                cycle = path[path.index(n):] + [n]
                problems.append("include cycle: " + " -> ".join(cycle))
            elif n not in state:
                visit(n)
        path.pop()
        state[m] = "done"

    for m in sorted({module_of(f) for f in files}):
        if m not in state:
            visit(m)

    # Rule 5: link units.
    if cmakelists is None:
        cmakelists = os.path.join(root, "..", "CMakeLists.txt")
    problems += check_link_units(cmakelists)
    # A core folder's file that includes a harness-only header through a chain
    # is caught by rule 1 (CORE folders use only CORE folders).
    return problems


def self_test():
    """Each rule, broken on purpose in a scratch copy, must be reported."""
    here = os.path.dirname(os.path.abspath(__file__))
    src = os.path.join(here, "..", "harness", "src")
    cmakelists = os.path.join(here, "..", "harness", "CMakeLists.txt")
    failures = []
    if check(src, cmakelists):
        failures.append("the real tree does not pass")
    cases = [
        ("base/timing.hpp", '#include "trace/tracing.hpp"\n', "base/ may not use trace/"),
        ("sweep/merge.cpp", '#include "tune/tune.hpp"\n', "sweep/ may not use tune/"),
        ("tune/tune.cpp", '#include "sweep/sweep.hpp"\n', "tune/ may not use sweep/"),
        ("run/run.cpp", '#include "cli/terminal.hpp"\n', "run/ may not use cli/"),
        ("report/run_report.cpp", "#include <OpenImageIO/imageio.h>\n", "allowed only in report/images.cpp"),
        ("measure/stages.cpp", "#include <CLI/CLI.hpp>\n", "allowed only in cli/"),
        ("sweep/sweep.cpp", "#include <embree3/rtcore.h>\n", "allowed only in trace/"),
        ("sweep/sweep.cpp", '#include "trace/structures.hpp"\n', "sees Embree's header"),
        ("trace/trace_results.hpp", '#include "trace/tracing.hpp"\n', "include cycle"),
        ("records/grid_lists.cpp", '#include "trace/views.hpp"\n', "records/ may not use trace/"),
    ]
    # Rule 5, broken in a scratch copy of harness/CMakeLists.txt: (the text
    # to replace, its replacement, the expected report).
    link_cases = [
        ("clusterlab_folder(records CORE USES base scene cluster",
         "clusterlab_folder(records CORE USES scene cluster", "does not link clusterlab_base"),
        ("clusterlab_folder(cluster CORE USES base scene", "clusterlab_folder(cluster USES base scene",
         "which is built only with the harness"),
        ("clusterlab_folder(compare CORE USES base", "clusterlab_folder(compare CORE USES base trace",
         "which compare/ may not use"),
        ("clusterlab_folder(tune USES", "clusterlab_tune_gone(tune USES", "tune/: no clusterlab_folder(tune"),
    ]
    with open(cmakelists, encoding="utf-8") as f:
        cmake_text = f.read()
    for old, new, expected in link_cases:
        if old not in cmake_text:
            failures.append(f"the self-test's case '{old}' is not in harness/CMakeLists.txt")
            continue
        scratch = tempfile.mkdtemp()
        try:
            copy = os.path.join(scratch, "CMakeLists.txt")
            with open(copy, "w", encoding="utf-8") as f:
                f.write(cmake_text.replace(old, new, 1))
            found = check(src, copy)
            if not any(expected in p for p in found):
                failures.append(f"CMakeLists.txt with '{new}': expected '{expected}', got {found}")
        finally:
            shutil.rmtree(scratch)
    for path, line, expected in cases:
        scratch = tempfile.mkdtemp()
        try:
            copy = os.path.join(scratch, "src")
            shutil.copytree(src, copy)
            with open(os.path.join(copy, path), "a", encoding="utf-8") as f:
                f.write(line)
            found = check(copy, cmakelists)
            if not any(expected in p for p in found):
                failures.append(f"{path} + {line.strip()}: expected '{expected}', got {found}")
        finally:
            shutil.rmtree(scratch)
    for f in failures:
        print("check-includes self-test:", f)
    print("check-includes self-test:",
          "failed" if failures else f"every rule caught ({len(cases) + len(link_cases)} cases)")
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    root = argv[1] if len(argv) >= 2 else os.path.join(here, "..", "harness", "src")
    problems = check(root, argv[2] if len(argv) == 3 else None)
    for p in problems:
        print("check-includes:", p)
    if not problems:
        print(f"check-includes: every include of {os.path.relpath(root)} follows the floor plan and links")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
