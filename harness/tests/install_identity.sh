#!/usr/bin/env bash
# ctest: the installed command knows what it is. `cmake --install` into a
# temporary prefix gives bin/clusterlab beside bin/plot_sweep.py and
# share/clusterlab/sweep-array.sbatch; the installed `clusterlab --version`
# names the source tree's HEAD, and a tiny run from the prefix records the
# same commit in run.json. Then cmake/BuildIdentity.cmake on a scratch git
# repository: a commit made after the header was written changes it (as
# the next incremental build does), a modified tracked file marks the tree
# dirty, and a build with nothing new leaves the header untouched.
#   install_identity.sh BUILD_DIR SOURCE_DIR WORK_FOLDER
set -uo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "install_identity: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$work/prefix" > "$work/install.txt" 2>&1 || { cat "$work/install.txt"; fail "install failed"; }
for f in bin/clusterlab bin/plot_sweep.py share/clusterlab/sweep-array.sbatch; do
  [ -x "$work/prefix/$f" ] || fail "$f was not installed (or is not executable)"
done
version=$("$work/prefix/bin/clusterlab" --version) || fail "--version failed"
echo "install_identity: $version"
if head=$(git -C "$source" rev-parse HEAD 2> /dev/null); then
  [[ $version == *"commit $head"* ]] \
    || fail "--version does not name HEAD $head (a binary built before the last commit? build again): $version"
fi
"$work/prefix/bin/clusterlab" run --triangles 2000 --method morton --width 16 --height 12 --ao-samples 1 --no-images \
  --out "$work/run" > /dev/null || fail "a run of the installed command failed"
recorded=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['environment']['git_commit'])" \
  "$work/run/run.json")
[[ $version == *"commit $recorded"* ]] || fail "run.json records $recorded, --version says: $version"

# The identity script itself, on a repository of its own.
repo=$work/repo header=$work/identity.hpp
mkdir -p "$repo" && git -C "$repo" init -q && echo a > "$repo/file"
git -C "$repo" add file && git -C "$repo" -c user.name=t -c user.email=t@t commit -qm one || fail "git commit"
identity() { cmake -DSOURCE_DIR="$repo" -DOUTPUT="$header" -DVERSION=9.9 -P "$source/cmake/BuildIdentity.cmake"; }
identity && grep -q "kCommit  = \"$(git -C "$repo" rev-parse HEAD)\"" "$header" || fail "the header does not name HEAD"
grep -q "kDirty   = false" "$header" || fail "a clean tree is marked dirty"
before=$(stat -c %Y.%N "$header" 2> /dev/null || stat -c %Y "$header")
sleep 1.1 && identity
[ "$(stat -c %Y.%N "$header" 2> /dev/null || stat -c %Y "$header")" = "$before" ] || fail "an unchanged tree rewrote the header"
echo b > "$repo/file" && identity && grep -q "kDirty   = true" "$header" || fail "a modified tracked file is not dirty"
git -C "$repo" -c user.name=t -c user.email=t@t commit -qam two && identity
grep -q "kCommit  = \"$(git -C "$repo" rev-parse HEAD)\"" "$header" || fail "a new commit did not change the header"
grep -q "kDirty   = false" "$header" || fail "the tree is clean again after the commit"
echo "install_identity: installed, --version and run.json name HEAD; the header follows commits and edits"
