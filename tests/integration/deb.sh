#!/usr/bin/env bash
# The Debian package: cpack builds fiatlux_<version>_<arch>.deb; its Depends names the Debian 12
# runtime packages (each one a real package, known to dpkg here); unpacked into a clean folder,
# its binary lints with its own spec and its CMake package is found there (relocatable).
# Not installed with apt here: that would change this machine.
# Usage: deb.sh CPACK CMAKE BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR
set -uo pipefail
cpack=$1 cmake=$2 build=$3 src=$4 work=$5 generator=$6
source "$(dirname "$0")/lib.sh"
command -v dpkg-deb >/dev/null || fail "dpkg-deb not found"
rm -rf "$work" && mkdir -p "$work"

run "$work/cpack.log" "$cpack" --config "$build/CPackConfig.cmake" -G DEB -B "$work/pkg"
expect_rc 0 "cpack -G DEB" "$work/cpack.log"
shopt -s nullglob; debs=("$work"/pkg/fiatlux_*.deb); shopt -u nullglob
((${#debs[@]} == 1)) || { cat "$work/cpack.log" >&2; fail "expected one fiatlux_*.deb, found: ${debs[*]:-none}"; }
deb=${debs[0]}
arch=$(dpkg --print-architecture)
[[ $(basename "$deb") =~ ^fiatlux_[0-9]+\.[0-9]+\.[0-9]+_${arch}\.deb$ ]] || fail "unexpected name $(basename "$deb")"

dpkg-deb -I "$deb" >"$work/info.txt" || fail "dpkg-deb -I failed"
[[ $(dpkg-deb -f "$deb" Package) == fiatlux ]] || fail "Package is not fiatlux"
depends=$(dpkg-deb -f "$deb" Depends)
[[ -n $depends ]] || fail "the package has no Depends"
# Each dependency (alternatives split, version constraints dropped) is a real Debian package.
names=$(tr ',|' '\n\n' <<<"$depends" | sed -e 's/(.*)//' -e 's/[[:space:]]//g' | sed '/^$/d' | sort -u)
for name in $names; do
  dpkg-query -W "$name" >/dev/null 2>&1 || fail "Depends names '$name', which dpkg does not know"
done
# The libraries the binary needs at run time, linked (libEGL, OSMesa, libpng, the C++ runtime) or
# loaded by them (Mesa's EGL and its llvmpipe driver).
for need in libc6 libstdc++6 libgcc-s1 libegl1 libosmesa6 libpng16-16 libegl-mesa0 libgl1-mesa-dri; do
  grep -qx "$need" <<<"$names" || fail "Depends lacks $need: $depends"
done

dpkg-deb -c "$deb" >"$work/contents.txt" || fail "dpkg-deb -c failed"
for f in ./usr/bin/fiatlux ./usr/share/fiatlux/specs/cse167.json ./usr/lib/cmake/fiatlux/fiatluxConfig.cmake; do
  grep -q " $f\$" "$work/contents.txt" || { cat "$work/contents.txt" >&2; fail "the package lacks $f"; }
done

root=$work/root
mkdir "$root" && dpkg-deb -x "$deb" "$root" || fail "dpkg-deb -x failed"
run "$work/ref.log" "$root/usr/bin/fiatlux" lint "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag"
expect_rc 0 "the unpacked fiatlux on shaders/reference" "$work/ref.log"
run "$work/slides.log" "$root/usr/bin/fiatlux" lint "$src/shaders/examples/seed-slides/shader.vert" "$src/shaders/examples/seed-slides/shader.frag"
expect_rc 1 "the unpacked fiatlux on the slides' example" "$work/slides.log"
expect_grep ': error: .*\[varying-bool\]$' "$work/slides.log" "the unpacked fiatlux on the slides' example"
printf 'not json\n' >"$root/usr/share/fiatlux/specs/cse167.json"
run "$work/spec.log" "$root/usr/bin/fiatlux" lint "$src/shaders/reference/shader.vert" "$src/shaders/reference/shader.frag"
expect_rc 2 "the unpacked fiatlux with its spec broken" "$work/spec.log"
expect_grep "$root/usr/share/fiatlux/specs/cse167.json" "$work/spec.log" "the unpacked binary's default spec"
cp "$src/specs/cse167.json" "$root/usr/share/fiatlux/specs/cse167.json"

# The package's CMake config, built for /usr, found under the unpacked tree.
probe=$work/find
mkdir -p "$probe"
cat >"$probe/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.20)
project(find_fiatlux NONE)
find_package(fiatlux 0.1 REQUIRED)
message(STATUS "fiatlux_EXECUTABLE=${fiatlux_EXECUTABLE}")
message(STATUS "fiatlux_SPEC_DIR=${fiatlux_SPEC_DIR}")
message(STATUS "fiatlux_VERSION=${fiatlux_VERSION}")
CM
run "$work/find.log" "$cmake" -S "$probe" -B "$probe/build" -G "$generator" -DCMAKE_PREFIX_PATH="$root/usr"
expect_rc 0 "find_package(fiatlux) in the unpacked package" "$work/find.log"
expect_grep "fiatlux_EXECUTABLE=$root/usr/bin/fiatlux\$" "$work/find.log" "the imported executable"
expect_grep "fiatlux_SPEC_DIR=$root/usr/share/fiatlux/specs\$" "$work/find.log" "the spec folder"
echo "deb: ok ($(basename "$deb"); Depends: $depends)"
