#!/usr/bin/env bash
# Installs the Debian 12 packages apex needs, only those missing. Sourced by run.sh and test.sh.
set -euo pipefail
APEX_PACKAGES=(build-essential cmake pkg-config git
  libode-dev libeigen3-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsqlite3-dev     # the lap database (store/: best laps, sessions, race results)
  zlib1g-dev         # CRC32 of replay file chunks (io/replay_file)
  libpng-dev         # tools/terraingen writes the example terrain's 16-bit height map (stb writes 8 bits only)
  libhdf5-dev        # telemetry as HDF5 (io/telemetry: .h5 files that h5py, pandas, MATLAB open)
  gnuplot-nox        # apex plot draws its PNG and SVG files with gnuplot
  libassimp-dev libstb-dev
  libopenimageio-dev # textures in every format track libraries use (SGI .rgb of TORCS / Speed Dreams, TIFF, DDS)
  libsdl2-dev        # apex drive, calibrate, wheels: window, GL context, events, joysticks, haptics (APEX_BUILD_APP)
  libopenal-dev      # car sound (apex drive, apex sound)
  libglew-dev        # apex drive: OpenGL 3.3 core entry points
  libimgui-dev       # apex drive: pause menu and info overlay (Dear ImGui 1.86 with SDL2/OpenGL3 backends)
  libgl1-mesa-dri    # render tests and --offscreen: Mesa llvmpipe software rasterizer
  libegl-mesa0       # render tests and --offscreen: EGL for SDL's offscreen video driver
)
missing=()
for p in "${APEX_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "apex: installing missing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# `source scripts/deps.sh fuzz` (scripts/fuzz.sh): clang and its libFuzzer runtime.
if [ "${1:-}" = fuzz ]; then
  fuzz=()
  for p in clang libclang-rt-14-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || fuzz+=("$p")
  done
  if [ ${#fuzz[@]} -gt 0 ]; then
    echo "apex: installing the fuzzing toolchain: ${fuzz[*]}"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${fuzz[@]}"
  fi
fi
# `source scripts/deps.sh test` (test.sh): also the X server and key sender of the real-window driving test,
# best effort: without them that one test is skipped, nothing fails.
if [ "${1:-}" = test ]; then
  extra=()
  for p in xvfb xdotool; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || extra+=("$p")
  done
  if [ ${#extra[@]} -gt 0 ]; then
    echo "apex: installing optional test packages: ${extra[*]}"
    { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
        "${extra[@]}"; } || echo "apex: could not install ${extra[*]}: the real-window driving test will be skipped"
  fi
  # The one-node Slurm cluster of the sweep test (tests/sweep_slurm_test.sh) and GNU parallel (--backend
  # parallel), best effort as well: without them those parts are skipped.
  cluster=()
  for p in slurmctld slurmd slurm-client munge parallel; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || cluster+=("$p")
  done
  if [ ${#cluster[@]} -gt 0 ]; then
    echo "apex: installing optional test packages: ${cluster[*]}"
    { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
        "${cluster[@]}"; } || echo "apex: could not install ${cluster[*]}: the Slurm sweep test will be skipped"
  fi
fi
