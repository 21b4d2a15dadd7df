#!/usr/bin/env bash
# Installs the Debian 12 packages Facet builds and runs with, only those that are missing, so a
# second run costs a second. Nothing is downloaded except these packages.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config              # build
  mesa-vulkan-drivers libvulkan-dev             # lavapipe (Vulkan on the CPU) and the loader
  vulkan-validationlayers                       # Khronos validation layer: tests run with it
  glslang-tools glslang-dev spirv-tools         # GLSL -> SPIR-V, spirv-val
  libglm-dev nlohmann-json3-dev                 # maths, scene files
  libglfw3-dev libtinygltf-dev                  # windowed demo, glTF
  libopenimageio-dev                            # image output
  libpng-dev                                    # PNG reading without OpenImageIO
  libdeflate-dev                                # PNG output: DEFLATE (third_party_notes.md)
  libgtest-dev                                  # test suite
  clang libclang-rt-14-dev                      # loader fuzzing (scripts/fuzz.sh): libFuzzer
  xvfb xauth                                    # window tests on a machine without a display
  python3                                       # benchmark driver
  python3-matplotlib                            # the study's charts (scripts/study.sh)
  python3-yaml                                  # docs/BATCH.md's Kubernetes manifest, parsed by its test
  doxygen                                       # the API reference (docs/Doxyfile), built warning-free by its test
  # A one-node Slurm cluster for the test of docs/BATCH.md's array script (tests/batch); the
  # test starts and stops its own daemons in a scratch folder, the packages' services stay off.
  slurm-wlm slurmctld slurmd slurm-client munge
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
if [[ $(id -u) -eq 0 ]]; then
  sudo=()
elif command -v sudo >/dev/null; then
  sudo=(sudo)
else
  echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
