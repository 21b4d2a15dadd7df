#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The installed tree, tested as another project would use it:
#   1. cmake --install into a scratch prefix, then move the prefix (the tree is relocatable);
#   2. examples/ configured against it with find_package(Facet 1.0), built and run;
#   3. the installed facet: --version, the default scene as PNG and as JPEG (which needs the image
#      module: it must come from the installed lib/facet, not the build tree);
#   4. facet.pc: pkg-config --cflags --libs, and a program built with those flags alone;
#   5. cpack -G DEB, unpacked into a scratch root with dpkg -x; facet --version from its PATH.
# Usage: scripts/test_install.sh [BUILD_DIR]   (default build/release; built already, or it is
# configured and built here as the release preset is). Run by ctest as packaging.InstallAndConsume.
set -euo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
build_dir=$(realpath -m "${1:-$source_dir/build/release}")
jobs=${FACET_JOBS:-2}

if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFACET_WERROR=ON
  cmake --build "$build_dir" -j "$jobs"
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/facet-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
fail() {
  echo "test_install: FAILED: $*" >&2
  exit 1
}
step() { echo "test_install: $*"; }

# 1. Install, then move: nothing may depend on the prefix the install was made with.
cmake --install "$build_dir" --prefix "$scratch/staged" >"$scratch/install.log"
mv "$scratch/staged" "$scratch/prefix"
prefix="$scratch/prefix"
for file in bin/facet bin/facet_batch bin/facet_view bin/facet_bench lib/facet/libfacet_image_io.so \
  include/facet/renderer.hpp include/facet/version.hpp lib/cmake/Facet/FacetConfig.cmake \
  lib/cmake/Facet/FacetConfigVersion.cmake lib/cmake/Facet/FacetTargets.cmake \
  lib/pkgconfig/facet.pc share/doc/Facet/README.md share/doc/Facet/LICENSE; do
  [[ -e "$prefix/$file" ]] || fail "the install has no $file"
done
if [[ -e "$prefix/lib/libfacet_engine.a" ]]; then engine=lib/libfacet_engine.a; else engine=lib/libfacet_engine.so; fi
[[ -e "$prefix/$engine" ]] || fail "the install has no engine library"
step "installed $(find "$prefix" -type f | wc -l) files ($engine, $(ls "$prefix/include/facet" | wc -l) headers)"

# 2. The examples, against the installed package only.
cmake -S "$source_dir/examples" -B "$scratch/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$scratch/examples-configure.log" ||
  { cat "$scratch/examples-configure.log"; fail "examples/ did not configure against the prefix"; }
cmake --build "$scratch/examples" -j "$jobs" >"$scratch/examples-build.log" ||
  { cat "$scratch/examples-build.log"; fail "examples/ did not build"; }
if grep -q "$source_dir/engine\|$build_dir" "$scratch/examples/build.ninja"; then
  fail "the examples' build refers to Facet's source or build tree, not the install"
fi
"$scratch/examples/render_scene" - "$scratch/scene.png"
[[ "$(head -c 8 "$scratch/scene.png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] ||
  fail "render_scene wrote no PNG"
"$scratch/examples/render_gltf" "$source_dir/tests/data/gltf/tinygltf-cases/box01.glb"

# 3. The installed tool; the image module must be the installed one.
version=$("$prefix/bin/facet" --version)
[[ "$version" =~ ^facet\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "facet --version printed '$version'"
step "$version"
"$prefix/bin/facet" -q -o "$scratch/default.png"
LD_DEBUG=files "$prefix/bin/facet" -q -o "$scratch/default.jpg" 2>"$scratch/ld.log"
[[ -s "$scratch/default.jpg" ]] || fail "the installed facet wrote no JPEG"
module=$(grep -o "file=[^ ]*libfacet_image_io.so" "$scratch/ld.log" | head -1 | cut -d= -f2)
[[ "$(realpath "$module")" == "$prefix/lib/facet/libfacet_image_io.so" ]] ||
  fail "the installed facet loaded its image module from '$module'"
step "installed facet: PNG and JPEG written, image module from $module"

# 4. pkg-config.
flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs facet)
include_dir=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --variable=includedir facet)
[[ "$(realpath "$include_dir")" == "$prefix/include" && "$flags" == *-lfacet_engine* ]] ||
  fail "pkg-config --cflags --libs facet gave '$flags'"
static_flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs --static facet)
step "pkg-config --cflags --libs facet: $flags"
# shellcheck disable=SC2086  # the flags are words
c++ -std=c++20 -O1 "$source_dir/examples/render_scene.cpp" -o "$scratch/render_scene_pc" $static_flags \
  -Wl,-rpath,"$prefix/lib"  # a shared engine outside the loader's default paths
"$scratch/render_scene_pc" - "$scratch/scene_pc.png" >/dev/null

# 5. The .deb: facet on PATH from the unpacked package.
(cd "$build_dir" && cpack -G DEB -B "$scratch/deb" >"$scratch/cpack.log") ||
  { cat "$scratch/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$scratch"/deb/facet_*.deb)
dpkg-deb -c "$deb" >"$scratch/deb-contents.txt"
grep -q '\./usr/bin/facet$' "$scratch/deb-contents.txt" || fail "the package has no /usr/bin/facet"
grep -q '\./usr/lib/facet/libfacet_image_io.so$' "$scratch/deb-contents.txt" ||
  fail "the package has no /usr/lib/facet/libfacet_image_io.so"
step "$(basename "$deb"): $(wc -l <"$scratch/deb-contents.txt") entries; Depends: $(dpkg-deb -f "$deb" Depends)"
dpkg -x "$deb" "$scratch/root"
deb_version=$(PATH="$scratch/root/usr/bin:$PATH" facet --version)
[[ "$deb_version" == "$version" ]] || fail "the package's facet --version printed '$deb_version'"
LD_DEBUG=files PATH="$scratch/root/usr/bin:$PATH" facet -q -o "$scratch/deb.jpg" 2>"$scratch/ld-deb.log"
module=$(grep -o "file=[^ ]*libfacet_image_io.so" "$scratch/ld-deb.log" | head -1 | cut -d= -f2)
[[ "$(realpath "$module")" == "$scratch/root/usr/lib/facet/libfacet_image_io.so" ]] ||
  fail "the package's facet loaded its image module from '$module'"
step "the package's facet runs from PATH: $deb_version"
echo "test_install: all checks passed"
