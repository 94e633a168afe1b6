#!/usr/bin/env bash
# Installs the finished build into a temporary prefix, moves the prefix elsewhere (nothing may
# point back at the build, the source or the first prefix), runs `octamp examples`, `scene` and
# `render` from it, builds the consumer project against it with find_package(octamp), and builds
# the Debian package and checks its contents.
#   test_install.sh BUILD_DIR SOURCE_DIR CMAKE CPACK GENERATOR
set -euo pipefail
build="$1" source="$2" cmake="$3" cpack="$4" generator="$5"
work="$(mktemp -d /tmp/octamp-install.XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "test_install: FAILED: $*" >&2; exit 1; }

echo "== install into a prefix, then move it"
"$cmake" --install "$build" --prefix "$work/first" >/dev/null
mv "$work/first" "$work/moved"
prefix="$work/moved"
for f in bin/octamp bin/octamp-sim lib/liboctamp_core.a lib/liboctamp_planning.a lib/liboctamp_sim.a \
         include/octamp/core/planning/planner.hpp include/octamp/sim/world/world.hpp \
         lib/cmake/octamp/octampConfig.cmake lib/cmake/octamp/octampConfigVersion.cmake \
         share/octamp/models/scenes/pouring.xml share/octamp/scenarios/stacking/domain.pddl \
         share/octamp/scripts/plot_figures.py; do
  [ -e "$prefix/$f" ] || fail "the install tree lacks $f"
done
# the tests' views of a module's internals are no API
if find "$prefix/include" -name '*_testing.hpp' | grep -q .; then fail "the install tree has a *_testing.hpp"; fi
# an installed octamp must not know where it was built: no path of the checkout or the build
for exe in octamp octamp-sim; do
  for p in "$source" "$build"; do
    if grep -qaF "$p/" "$prefix/bin/$exe"; then fail "bin/$exe holds the path $p"; fi
  done
done

echo "== the programs, run from the moved prefix, away from the source"
cd "$work"
unset OCTAMP_DATA_DIR
version="$("$prefix/bin/octamp" --version)"
echo "$version"
grep -qF "data $prefix/share/octamp (beside the executable)" <<<"$version" || fail "--version names no data in the prefix"
"$prefix/bin/octamp" examples > examples.txt || fail "octamp examples exited $?"
grep -q "stacking (paper Table II initial state): solved" examples.txt || fail "examples did not plan stacking"
grep -q "pouring (paper Table II initial state): solved" examples.txt || fail "examples did not plan pouring"
"$prefix/bin/octamp" scene --task pouring --seed 3 > scene.pddl || fail "octamp scene exited $?"
grep -q "(:init" scene.pddl || fail "octamp scene printed no problem"
"$prefix/bin/octamp" render --task stacking --seed 3 --width 160 --height 120 --no-shadows -o scene.png ||
  fail "octamp render exited $?"
[ "$(head -c 8 scene.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "render wrote no PNG"
# a data folder named explicitly but wrong is an error, not a silent fallback
set +e
"$prefix/bin/octamp" --data-dir "$work" examples > /dev/null 2> bad.txt
rc=$?
set -e
[ "$rc" = 31 ] || fail "a --data-dir without data exited $rc, not 31 (bad input)"
grep -qF "holds no octamp data" bad.txt || fail "no clear message for a --data-dir without data"

if [ -d "$build/python/octamp" ]; then
  echo "== the Python package, from the moved prefix"
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import octamp; d = octamp.data_dir()[0]; assert d == '$prefix/share/octamp', d; print('octamp', octamp.__version__, d)" ||
    fail "the installed Python package did not import or found no data in the prefix"
fi

echo "== a consumer project: find_package(octamp), octamp::core and octamp::sim"
"$cmake" -S "$source/tests/install/consumer" -B "$work/consumer" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" > consumer-configure.txt || { cat consumer-configure.txt; fail "the consumer did not configure"; }
"$cmake" --build "$work/consumer" -j 2 > consumer-build.txt || { cat consumer-build.txt; fail "the consumer did not build"; }
"$work/consumer/plan_stacking" | tee plan.txt
grep -q "plan of 12 steps" plan.txt || fail "the consumer planned no 12-step stacking plan"
"$work/consumer/load_scene" || fail "the consumer could not load the pouring scene"

echo "== the Debian package"
( cd "$build" && "$cpack" -G DEB -B "$work/deb" > "$work/cpack.txt" ) || { cat "$work/cpack.txt"; fail "cpack -G DEB failed"; }
deb="$(ls "$work"/deb/octamp_*.deb)"
dpkg-deb -c "$deb" > contents.txt
for f in ./usr/bin/octamp ./usr/bin/octamp-sim ./usr/lib/liboctamp_core.a ./usr/lib/cmake/octamp/octampConfig.cmake \
         ./usr/include/octamp/core/planning/planner.hpp ./usr/share/octamp/models/scenes/stacking.xml \
         ./usr/share/octamp/scenarios/pouring/domain.pddl; do
  grep -qF " $f" contents.txt || fail "the .deb lacks $f"
done
if [ -d "$build/python/octamp" ]; then
  grep -qE " \./usr/lib/python3/dist-packages/octamp/_octamp\..*\.so" contents.txt || fail "the .deb lacks the Python extension"
  grep -qF " ./usr/lib/python3/dist-packages/octamp/__init__.py" contents.txt || fail "the .deb lacks the Python package"
fi
depends="$(dpkg-deb -f "$deb" Depends)"
echo "Depends: $depends"
for p in libmujoco libosmesa6 libstdc++6; do
  grep -q "$p" <<<"$depends" || fail "the .deb does not depend on $p"
done
echo "test_install: ok ($(basename "$deb"), $(wc -l < contents.txt) entries)"
