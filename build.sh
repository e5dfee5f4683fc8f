#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a result:
#   ./build.sh lights [sample options]   install what is missing, build, render the Lights sample to
#                                        build/lights.png, and show it in a window if there is a display
#   ./build.sh test                      install what is missing, build, run the whole test suite:
#                                        the release build's tests, then the asan preset's (ASan+UBSan,
#                                        and a 60-second libFuzzer run) and the tsan preset's
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake ninja-build g++ pkg-config python3 libglm-dev libopenimageio-dev libhwy-dev
          libgtest-dev libgmock-dev libbenchmark-dev mingw-w64-common libsdl2-dev xvfb x11-apps
          g++-mingw-w64-x86-64 clang libclang-rt-14-dev valgrind nlohmann-json3-dev python3-matplotlib
          libosmesa6-dev libvulkan-dev libvulkan1 mesa-vulkan-drivers glslang-dev spirv-tools vulkan-validationlayers
          libfreetype-dev libfontconfig-dev fonts-liberation2 zlib1g-dev libpng-dev time
          libmeshoptimizer-dev)

install_missing() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "build.sh: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
    cmake --build build
}

case "${1:-}" in
lights)
    shift
    install_missing
    build
    ./build/samples/lights --out build/lights.png "$@"
    # With a display, the SDK-style tutorial also runs in a window (Escape closes it).
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ "${D3D9EMU_HEADLESS:-0}" = 0 ]; then
        ./build/samples/tutorials/tutorial_lights
    fi
    ;;
test)
    install_missing
    build
    ctest --test-dir build --output-on-failure -j "$(nproc)"
    for preset in asan tsan; do
        echo "build.sh: the $preset preset"
        cmake --preset "$preset" > /dev/null
        cmake --build --preset "$preset"
        ctest --preset "$preset"
    done
    ;;
*)
    echo "usage: $0 lights [--size WxH] [--frames N] | test" >&2
    exit 2
    ;;
esac
