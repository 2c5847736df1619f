#!/usr/bin/env bash
# Uses the toolchain as someone would who installs it: the Debian packages `make deb`
# builds are unpacked into a scratch root, and from there the tools run, the man page opens,
# and examples/ builds against the library (find_package, then pkg-config) and retrieves a
# tree, and annotates, merges and retrieves as the tools do in turn; then `cmake --install --prefix` (make install PREFIX=) is checked the same way.
#   install_test.sh BUILD_DIR SOURCE_DIR DATA_DIR
set -euo pipefail
build=$1 source=$2 data=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }

# The packages, built from this build tree (as make deb does, into a folder of their own).
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/packages" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack failed"; }
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
root=$work/root
packages="foon libfoon-dev"
[ -n "${FOON_PYTHON_MODULE:-}" ] && packages="$packages python3-foon"
for package in $packages; do
  deb=$work/packages/${package}_${version}_$(dpkg --print-architecture).deb
  [ -f "$deb" ] || fail "no $deb"
  [ "$(dpkg-deb -f "$deb" Package)" = "$package" ] || fail "$deb is not the package $package"
  dpkg-deb -x "$deb" "$root"
done

# What the packages hold, and nothing of the build tree.
for path in bin/foon-annotate bin/foon-merge bin/foon-retrieve share/man/man1/foon-merge.1.gz \
  share/bash-completion/completions/foon-retrieve share/foon/schemas/annotation.schema.json \
  include/foon/core/foon.h include/foon/search/search.h lib/libfoon_core.a lib/libfoon_search.a lib/cmake/foon/foon-config.cmake \
  lib/pkgconfig/foon.pc; do
  [ -e "$root/usr/$path" ] || fail "the packages lack /usr/$path"
done
detail=$(find "$root/usr/include/foon" -name detail -o -name '*layout*' -o -name 'hash_tables.h')
[ -z "$detail" ] || fail "the packages install detail headers: $detail"
if grep -rqF "$build" "$root/usr/lib/cmake" "$root/usr/lib/pkgconfig"; then fail "an installed file names the build tree"; fi

check_prefix() {  # PREFIX: the tools, the man page and the example, installed there
  local prefix=$1 name=$2
  "$prefix/bin/foon-merge" --help >"$work/help.txt"
  "$build/merger/foon-merge" --help | cmp -s - "$work/help.txt" || fail "$name: foon-merge --help differs"
  "$prefix/bin/foon-merge" --version | grep -qx "foon-merge $version" || fail "$name: foon-merge --version"
  # An installed --new points the editor at the installed schema.
  "$prefix/bin/foon-annotate" --new x --source y | head -1 |
    grep -qxF "# yaml-language-server: \$schema=$(realpath "$prefix")/share/foon/schemas/annotation.schema.json" ||
    fail "$name: foon-annotate --new does not name the installed schema"
  MANWIDTH=100 man -l "$prefix/share/man/man1/foon-merge.1.gz" >"$work/man.txt" 2>/dev/null ||
    fail "$name: man -l foon-merge.1.gz failed"
  grep -q -- '--suggest-labels FILE' "$work/man.txt" || fail "$name: the man page lacks --suggest-labels"

  cmake -S "$source/examples" -B "$work/example-$name" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_ROOT_PATH="" >"$work/cmake.log" 2>&1 || { cat "$work/cmake.log" >&2; fail "$name: cmake"; }
  cmake --build "$work/example-$name" >"$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "$name: build"; }
  local example=$work/example-$name/retrieve_tree
  (cd "$source/examples" && "$example" tea/foon.txt tea/kitchen.json tea/goals.json) >"$work/tea.txt"
  diff -u "$source/examples/tea/expected.txt" "$work/tea.txt" || fail "$name: the example's tree differs"

  # What the three installed tools do in turn, done by one program through the library:
  # its plan is foon-retrieve's for the merge of the annotation's subgraph with the FOON.
  (cd "$source/examples" && "$work/example-$name/annotate_merge_retrieve" tea/sweet-tea.yaml tea/foon.txt \
    tea/kitchen-with-honey.json tea) >"$work/sweet-tea.txt" 2>/dev/null || fail "$name: annotate_merge_retrieve failed"
  (cd "$source/examples" && "$prefix/bin/foon-annotate" -q --format json tea/sweet-tea.yaml -o "$work/sweet-tea.json" &&
    "$prefix/bin/foon-merge" -q tea/foon.txt "$work/sweet-tea.json" -o "$work/sweet-merged.json" &&
    "$prefix/bin/foon-retrieve" -q --foon "$work/sweet-merged.json" --kitchen tea/kitchen-with-honey.json --goal tea \
      --method optimal --format plan) >"$work/sweet-tools.txt" 2>/dev/null || fail "$name: the tools failed on sweet tea"
  grep -q '^3\. stir: ' "$work/sweet-tea.txt" || fail "$name: annotate_merge_retrieve's plan lacks the annotated stir"
  diff -u "$work/sweet-tools.txt" "$work/sweet-tea.txt" || fail "$name: annotate_merge_retrieve's plan differs from the tools'"

  # With pkg-config instead of CMake.
  local pc_dir=$prefix/lib/pkgconfig
  # shellcheck disable=SC2046
  g++ -std=c++20 -o "$work/by-pkg-config" "$source/examples/retrieve_tree.cc" \
    $(PKG_CONFIG_PATH=$pc_dir pkg-config --cflags --libs foon) || fail "$name: build with pkg-config"
  (cd "$source/examples" && "$work/by-pkg-config" tea/foon.txt tea/kitchen.json tea/goals.json) |
    diff -u "$source/examples/tea/expected.txt" - || fail "$name: the pkg-config build's tree differs"

  # The Python example, with the module installed there (the package's folder for /usr,
  # python3.X's for another prefix) and nothing else on the path.
  if [ -n "${FOON_PYTHON_MODULE:-}" ]; then
    local modules
    modules=$(dirname "$(ls "$prefix"/lib/python3*/dist-packages/foon.*.so)") || fail "$name: no Python module"
    [ "$prefix" != "$root/usr" ] || [ "$modules" = "$root/usr/lib/python3/dist-packages" ] ||
      fail "$name: the package's module is in $modules"
    PYTHONPATH=$modules /usr/bin/python3 -c 'import foon; print(foon.__file__)' | grep -q "^$modules/" ||
      fail "$name: foon is not imported from $modules"
    (cd "$source/examples" && PYTHONPATH=$modules /usr/bin/python3 retrieve_tree.py tea/foon.txt tea/kitchen.json \
      tea/goals.json) |
      diff -u "$source/examples/tea/expected.txt" - || fail "$name: the Python example's tree differs"
  fi
}
check_prefix "$root/usr" deb

# make install PREFIX=...: the same files, from cmake --install.
cmake --install "$build" --prefix "$work/prefix" >/dev/null
check_prefix "$work/prefix" install

# The real data: the course's universal FOON, by the installed library.
course=$data/foon-assignment
if [ -f "$course/FOON.txt" ]; then
  # (Exit 1: some goal has no tree from this kitchen without the utensils rule.)
  status=0
  "$work/example-deb/retrieve_tree" "$course/FOON.txt" "$course/kitchen.json" "$course/goal_nodes.json" \
    >"$work/course.txt" 2>/dev/null || status=$?
  [ "$status" -le 1 ] || fail "the example failed on the course's data (exit $status)"
  # Each goal's tree as long as the installed foon-retrieve's optimal one.
  awk '/^# goal: /{goal=substr($0, 9)} /^# [0-9]+ steps/{print goal ": " $2}' "$work/course.txt" >"$work/example-steps"
  { "$root/usr/bin/foon-retrieve" --foon "$course/FOON.txt" --kitchen "$course/kitchen.json" \
    --goals "$course/goal_nodes.json" --method optimal -o "$work/trees" 2>&1 || [ $? -eq 1 ]; } |
    sed -n 's/^foon-retrieve: note: \(.*\) by optimal: executable, \([0-9]*\) steps\{0,1\},.*/\1: \2/p' >"$work/tool-steps"
  [ -s "$work/tool-steps" ] || fail "foon-retrieve found no tree for the course's goals"
  diff -u "$work/tool-steps" "$work/example-steps" || fail "the example's trees differ from foon-retrieve's"
  # Boost.Graph's strong_components on the installed library's network: every loop that
  # makes one of foon-retrieve's trees not executable lies inside one it finds.
  "$work/example-deb/loops" "$course/FOON.txt" >"$work/loops.txt" 2>/dev/null || fail "the loops example failed"
  { "$root/usr/bin/foon-retrieve" --foon "$course/FOON.txt" --kitchen "$course/kitchen.json" \
    --goals "$course/goal_nodes.json" --motions "$course/motion.txt" --utensils "$course/utensils.txt" \
    -o "$work/trees-all" 2>&1 || [ $? -eq 1 ]; } >"$work/verdicts.txt"
  "$source/tests/install/loops_agree.py" "$work/loops.txt" "$work/verdicts.txt" || fail "the loops disagree"
  # The Python module from the unpacked python3-foon: the installed foon-retrieve's trees.
  if [ -n "${FOON_PYTHON_MODULE:-}" ]; then
    ls "$root/usr/lib/python3/dist-packages/"foon.*.so >/dev/null || fail "python3-foon lacks the module"
    "$source/tests/install/python_agrees.py" "$root/usr/bin/foon-retrieve" "$course" \
      "$root/usr/lib/python3/dist-packages" || fail "the Python module disagrees with foon-retrieve"
  fi
elif [ "${FOON_REQUIRE_DATASET:-0}" = 1 ]; then
  fail "no dataset at $data"
fi
echo "install test: the packages, make install, the man page and the example all work"
