#!/bin/sh
# SPDX-License-Identifier: MIT
# Builds penumbra-headless (if needed) and packs a relocatable folder that runs on a Linux x86-64
# machine with a Vulkan driver but none of the build machine's packages, whatever its glibc:
#   bin/penumbra-headless   stripped, no GLFW/X11 dependency
#   lib/                    every library ldd lists (glibc and its dynamic loader included),
#                           the Vulkan loader, and what NVIDIA's Vulkan driver links against
#   shaders/ resources/     the GLSL tree (compiled at start) and the scenes
#   run.sh                  the launcher (runs the binary through the bundled ld.so)
#   MANIFEST.txt            where each file came from
# Usage: tools/make_bundle.sh [OUT_DIR]   (default out/bundle; BUILD_DIR default build;
#        CMAKE_BUILD_PARALLEL_LEVEL default 1). See docs/bundle.md.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$root/out/bundle"}
build=${BUILD_DIR:-"$root/build"}
exe=penumbra-headless
# NVIDIA's Vulkan ICD (libGLX_nvidia.so.0) links these; a host without X11 packages lacks them.
driver_libs="libGLdispatch.so.0 libX11.so.6 libXext.so.6"

die() { echo "make_bundle: $*" >&2; exit 1; }

case "$out" in
  /*) ;;
  *) out="$(pwd)/$out" ;;
esac
if [ "$out" = "/" ] || [ "$out" = "$root" ]; then die "refusing to use $out as the bundle folder"; fi
# It is replaced: only an empty folder or an earlier bundle (with its MANIFEST.txt) may be there.
if [ -d "$out" ] && [ -n "$(ls -A "$out")" ] && [ ! -f "$out/MANIFEST.txt" ]; then
  die "$out is not empty and holds no earlier bundle; choose another folder"
fi

# 1. Build.
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-1} cmake --build "$build" --target "$exe"
bin="$build/$exe"
[ -x "$bin" ] || die "no $bin after the build"

# 2. Fresh folder.
rm -rf "$out"
mkdir -p "$out/bin" "$out/lib"
cp "$bin" "$out/bin/$exe"
strip --strip-all "$out/bin/$exe"
cp -R "$root/shaders" "$out/shaders"
cp -R "$root/resources" "$out/resources"
find "$out/shaders" -name '*.spv' -delete

manifest="$out/MANIFEST.txt"
{
  echo "penumbra-headless bundle"
  echo "source: $(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown)"
  echo "built on: $(uname -srm), $(ldd --version 2>/dev/null | head -n 1)"
  echo "files in lib/ (name <- source file [package]):"
} >"$manifest"

# copy_lib NAME PATH: lib/NAME from PATH (links followed), once.
copy_lib() {
  [ -e "$out/lib/$1" ] && return 0
  cp -L "$2" "$out/lib/$1"
  chmod 0755 "$out/lib/$1"
  pkg=$(dpkg -S "$(readlink -f "$2")" 2>/dev/null | head -n 1 | cut -d: -f1 || true)
  [ -z "$pkg" ] && pkg=$(dpkg -S "$2" 2>/dev/null | head -n 1 | cut -d: -f1 || true)
  ver=""
  [ -n "$pkg" ] && ver=$(dpkg-query -W -f='${Version}' "$pkg" 2>/dev/null || true)
  echo "  $1 <- $(readlink -f "$2") [${pkg:-?} ${ver}]" >>"$manifest"
}

# copy_deps FILE: everything ldd lists for FILE (the dynamic loader included).
copy_deps() {
  ldd "$1" >"$out/.ldd" || die "ldd $1 failed"
  if grep -q 'not found' "$out/.ldd"; then cat "$out/.ldd" >&2; die "$1 has unresolved libraries"; fi
  while read -r name arrow path _; do
    case "$name" in linux-vdso.so.*) continue ;; esac
    if [ "$arrow" = "=>" ]; then
      copy_lib "$name" "$path"
    else # the loader: "/lib64/ld-linux-x86-64.so.2 (0x...)"
      copy_lib "$(basename "$name")" "$name"
    fi
  done <"$out/.ldd"
  rm -f "$out/.ldd"
}

copy_deps "$bin"

# The rest of glibc, from libc's own folder: the driver may dlopen any of these, and a piece of
# the host's (different) glibc next to the bundled one would not work.
libc=$(ldd "$bin" | awk '$1 == "libc.so.6" { print $3 }')
[ -n "$libc" ] || die "ldd shows no libc.so.6"
libdir=$(dirname "$libc")
for name in libm.so.6 libmvec.so.1 libdl.so.2 libpthread.so.0 librt.so.1 libresolv.so.2 libutil.so.1 libanl.so.1; do
  [ -e "$libdir/$name" ] && copy_lib "$name" "$libdir/$name"
done

# What NVIDIA's driver needs, built against the bundled glibc (a newer host's own copies may not be).
for name in $driver_libs; do
  path=$(PATH="$PATH:/sbin:/usr/sbin" ldconfig -p | awk -v n="$name" '$1 == n && /x86-64/ { print $NF; exit }')
  if [ -n "$path" ]; then
    copy_lib "$name" "$path"
    copy_deps "$path"
  else
    echo "make_bundle: warning: $name not found on this machine; not bundled" >&2
  fi
done

# 3. Launcher.
cat >"$out/run.sh" <<'EOF'
#!/bin/sh
# SPDX-License-Identifier: MIT
# Runs the bundled penumbra-headless through the bundled dynamic loader and glibc, so the host's
# libraries and glibc version do not matter; only its Vulkan driver is used. See docs/bundle.md.
here=$(cd "$(dirname "$(readlink -f "$0")")" && pwd)
export PENUMBRA_SHADER_DIR="$here/shaders"
export PENUMBRA_RESOURCE_DIR="$here/resources"
tmp=${TMPDIR:-/tmp}
if [ -z "${XDG_CACHE_HOME:-}" ]; then
  XDG_CACHE_HOME="$tmp/penumbra-bundle-cache-$(id -u)"
  export XDG_CACHE_HOME
fi
mkdir -p "$XDG_CACHE_HOME" 2>/dev/null
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then # unset, the Vulkan loader prints harmless errors
  XDG_RUNTIME_DIR="$tmp/penumbra-bundle-runtime-$(id -u)"
  export XDG_RUNTIME_DIR
  mkdir -m 0700 "$XDG_RUNTIME_DIR" 2>/dev/null
fi
# The driver is found by the loader's own search (VK_ICD_FILENAMES / VK_DRIVER_FILES are left as
# the caller set them). Where a GPU machine keeps NVIDIA's manifest under /usr/local/nvidia/share
# and none is in the standard folders, add that folder to the search (XDG_DATA_DIRS).
nv=/usr/local/nvidia/share
if [ -z "${VK_ICD_FILENAMES:-}${VK_DRIVER_FILES:-}" ] && [ -e "$nv/vulkan/icd.d/nvidia_icd.json" ] &&
   ! ls /etc/vulkan/icd.d/nvidia* /usr/share/vulkan/icd.d/nvidia* /usr/local/share/vulkan/icd.d/nvidia* >/dev/null 2>&1; then
  XDG_DATA_DIRS="${XDG_DATA_DIRS:-/usr/local/share:/usr/share}:$nv"
  export XDG_DATA_DIRS
fi
# Bundled libraries first; the host's LD_LIBRARY_PATH (where its driver may live) after them.
exec "$here/lib/ld-linux-x86-64.so.2" --library-path "$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$here/bin/penumbra-headless" "$@"
EOF
chmod 0755 "$out/run.sh"

# 4. Check: through the bundled loader, every library of the binary resolves inside lib/.
"$out/lib/ld-linux-x86-64.so.2" --list --library-path "$out/lib" "$out/bin/$exe" >"$out/.ldd"
if grep -v 'linux-vdso' "$out/.ldd" | grep -v "$out/lib/" | grep -q .; then
  cat "$out/.ldd" >&2
  rm -f "$out/.ldd"
  die "some libraries resolve outside the bundle"
fi
rm -f "$out/.ldd"
if ldd "$bin" | grep -Eq 'libglfw|libX11|libxcb'; then die "$exe depends on GLFW/X11"; fi

echo "bundle: $out ($(du -sh "$out" | cut -f1))"

# 5. Embree alone is ~42 MiB, so the folder outgrows a device call's 64 MiB carry: also pack it
# as OUT_DIR.txz (unpack there with `tar xJf`).
tar -cJf "$out.txz" -C "$(dirname "$out")" "$(basename "$out")"
echo "packed: $out.txz ($(du -sh "$out.txz" | cut -f1))"
