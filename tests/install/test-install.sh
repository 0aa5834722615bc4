#!/bin/bash
# test-install.sh — install into a temporary prefix, build examples/embedding against the
# installed CMake package, run it; then make the Debian packages and check what they hold.
#
#   tests/install/test-install.sh BUILD_DIR SOURCE_DIR [CXX_COMPILER]
set -u
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
cxx=${3:-c++}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
prefix=$tmp/prefix

cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/ergo bin/generic-action-server bin/elevator-server bin/sonar-robot-server bin/squirrel-world \
         include/ergo/engine.hpp lib/libergo.a lib/cmake/ergo/ergoConfig.cmake \
         lib/cmake/ergo/ergoConfigVersion.cmake lib/cmake/ergo/ergoTargets.cmake \
         share/ergo/ev3/delivery_manager.py share/doc/ergo/guide.md share/doc/ergo/examples/README.md; do
  [ -e "$prefix/$f" ] || fail "$f was not installed"
done
echo "ok: installed into a prefix"

# The installed interpreter runs an installed example from anywhere.
out=$(cd "$tmp" && "$prefix/bin/ergo" -f "$prefix/share/doc/ergo/examples/embedding/lamps.scm" -e '(ergo-do (light-all))')
[ "$out" = "'(switch-on! (walk! 1) switch-on! (walk! 2) switch-on!)" ] || fail "installed ergo printed: $out"
echo "ok: the installed ergo runs"

# A C++ program that embeds ERGO, built against the installed package only.
cmake -S "$src/examples/embedding" -B "$tmp/embed" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  >"$tmp/embed.log" 2>&1 || { cat "$tmp/embed.log"; fail "configuring examples/embedding"; }
cmake --build "$tmp/embed" >>"$tmp/embed.log" 2>&1 || { cat "$tmp/embed.log"; fail "building examples/embedding"; }
out=$(cd "$src/examples/embedding" && "$tmp/embed/lamp-controller" lamps.scm 2>&1)
expected="ERGO found 5 actions
robot: performing switch-on!
robot: performing (walk! 1)
robot: performing switch-on!
robot: performing (walk! 2)
robot: performing switch-on!"
[ "$out" = "$expected" ] || { diff <(echo "$expected") <(echo "$out"); fail "lamp-controller's output"; }
out=$("$tmp/embed/lamp-controller" "$tmp/missing.scm" 2>&1) && fail "a missing program was not an error"
case $out in *missing.scm*) ;; *) fail "the error for a missing program does not name it: $out" ;; esac
echo "ok: a C++ program embeds the installed ERGO"

# The Debian packages.
(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pkg") >"$tmp/cpack.log" 2>&1 \
  || { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$(ls "$tmp"/pkg/ergo_*.deb 2>/dev/null) || fail "no ergo_*.deb"
dev=$(ls "$tmp"/pkg/ergo-dev_*.deb 2>/dev/null) || fail "no ergo-dev_*.deb"
dpkg-deb -c "$deb" >"$tmp/deb.list" && dpkg-deb -c "$dev" >"$tmp/dev.list" || fail "dpkg-deb -c"
grep -q '\./usr/bin/ergo$' "$tmp/deb.list" || fail "the ergo package has no /usr/bin/ergo"
grep -q '\./usr/bin/squirrel-world$' "$tmp/deb.list" || fail "the ergo package has no robot managers"
grep -q '\./usr/include/ergo/engine.hpp$' "$tmp/dev.list" || fail "ergo-dev has no engine.hpp"
grep -q '\./usr/lib/cmake/ergo/ergoConfig.cmake$' "$tmp/dev.list" || fail "ergo-dev has no CMake package"
dpkg-deb -f "$dev" Depends | grep -q '^ergo (= ' || fail "ergo-dev does not depend on ergo"
# What the packages unpack to works: ergo runs, and the CMake package is found there.
mkdir "$tmp/root"
dpkg-deb -x "$deb" "$tmp/root" && dpkg-deb -x "$dev" "$tmp/root" || fail "dpkg-deb -x"
# The package depends on the shared libraries ergo needs (dpkg-shlibdeps):
# libc always; libedit and GMP only when they are not linked in statically.
depends=$(dpkg-deb -f "$deb" Depends)
needed=$(objdump -p "$tmp/root/usr/bin/ergo" | awk '/NEEDED/ { print $2 }')
case $depends in *libc6*) ;; *) fail "the ergo package does not depend on libc6: $depends" ;; esac
for pair in libedit.so:libedit2 libgmp.so:libgmp10; do
  if grep -q "^${pair%%:*}" <<<"$needed"; then
    case $depends in *"${pair#*:}"*) ;; *) fail "ergo needs ${pair%%:*} but its package does not depend on ${pair#*:}" ;; esac
  fi
done
out=$("$tmp/root/usr/bin/ergo" -e '(ergo-simplan (lambda () #t) (list))' 2>&1)
[ "$out" = "Plan found after 0 ms.
'()" ] || fail "the packaged ergo printed: $out"
mkdir "$tmp/probe"
cat >"$tmp/probe/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(probe LANGUAGES CXX)
find_package(ergo 1.0 REQUIRED)
get_target_property(include ergo::ergo INTERFACE_INCLUDE_DIRECTORIES)
message(STATUS "ergo::ergo includes ${include}")
CMAKE
cmake -S "$tmp/probe" -B "$tmp/probe/build" -DCMAKE_PREFIX_PATH="$tmp/root/usr" -DCMAKE_CXX_COMPILER="$cxx" \
  >"$tmp/probe.log" 2>&1 || { cat "$tmp/probe.log"; fail "find_package(ergo) in the packaged files"; }
grep -q "ergo::ergo includes $tmp/root/usr/include" "$tmp/probe.log" || { cat "$tmp/probe.log"; fail "ergo::ergo's include directory"; }
echo "ok: cpack -G DEB made $(basename "$deb") and $(basename "$dev")"
