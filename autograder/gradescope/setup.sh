#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder image: the bundle (made by
# make_bundle.sh) is unpacked in /autograder/source, with fiatlux's sources in
# /autograder/source/fiatlux. Installs the Debian/Ubuntu packages fiatlux needs and builds it.
set -euo pipefail
src=${FIATLUX_SOURCE:-/autograder/source/fiatlux}
apt-get update
bash "$src/scripts/install-deps"
cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIATLUX_BUILD_TESTS=OFF
cmake --build "$src/build" -j"$(nproc)" --target fiatlux
# Gradescope calls /autograder/run_autograder.
cp "$src/autograder/gradescope/run_autograder" /autograder/run_autograder
chmod +x /autograder/run_autograder
"$src/build/fiatlux" --version
