#!/bin/sh
# Packs ppi-render and every library it needs that a machine without ParaView
# lacks into one tar.xz (see docs/headless.md).
#
#   Tools/pack-runtime.sh [--readers] [--mesa] BUILD_DIR OUT.tar.xz
#   Tools/pack-runtime.sh --check OUT.tar.xz DATA_FILE [ppi-render args...]
#
# Layout of the pack (ppi-render-runtime/):
#   ppi-render          the wrapper to run (sets LD_LIBRARY_PATH, then execs bin/ppi-render)
#   bin/ppi-render
#   lib/                our libraries, ParaView's VTK libraries and their less common deps
#   lib/fallback/       base libraries most systems have (libstdc++, zlib, ..., GLVND);
#                       used only when bin/ppi-render does not start without them
#   lib/mesa/           (--mesa) Mesa's llvmpipe: libOSMesa, libEGL_mesa, swrast_dri and
#                       LLVM, for EGL surfaceless / OSMesa on machines without a GPU driver
#   LIBRARIES.txt       every packed file: folder, size, where it came from
# --readers adds the PLOT3D and Exodus II reader modules and what they need (MPI,
# NetCDF, HDF5). glibc (libc, libm, ld-linux, ...) is never packed: the machine's
# must be 2.34 or newer (2.36 when lib/fallback's libstdc++ is used).
# --check unpacks into a temporary folder, renders DATA_FILE with a clean
# environment and no DISPLAY, and lists every library loaded from outside the pack.
set -eu

die() { echo "pack-runtime: error: $*" >&2; exit 1; }

# glibc: never packed.
is_glibc() {
  case "$1" in
    linux-vdso.so.*|ld-linux*.so.*|libc.so.*|libm.so.*|libdl.so.*|librt.so.*|libpthread.so.*|\
    libresolv.so.*|libutil.so.*|libanl.so.*|libmvec.so.*) return 0 ;;
  esac
  return 1
}
# Common base libraries and GLVND: packed as a fallback only.
is_fallback() {
  case "$1" in
    libstdc++.so.*|libgcc_s.so.*|libz.so.*|libzstd.so.*|liblzma.so.*|libexpat.so.*|libbsd.so.*|\
    libmd.so.*|libGL.so.*|libOpenGL.so.*|libGLX.so.*|libGLdispatch.so.*|libEGL.so.*) return 0 ;;
  esac
  return 1
}

# copy_deps DIR FILE...: FILE's resolved dependencies (ldd) into DIR (or fallback).
copy_deps() {
  dir=$1; shift
  for object in "$@"; do
    ldd "$object" | while read -r name arrow path rest; do
      [ "$arrow" = "=>" ] || continue
      [ -n "$path" ] && [ "$path" != "not" ] || die "$object: $name not found"
      is_glibc "$name" && continue
      target=$dir
      is_fallback "$name" && target=lib/fallback
      [ -e "$STAGE/lib/$name" ] || [ -e "$STAGE/lib/fallback/$name" ] || \
        [ -e "$STAGE/lib/mesa/$name" ] || { cp -L "$path" "$STAGE/$target/$name"; \
        echo "$target	$name	$path" >> "$STAGE/.sources"; }
    done
  done
}

if [ "${1:-}" = "--check" ]; then
  [ $# -ge 3 ] || die "usage: pack-runtime.sh --check OUT.tar.xz DATA_FILE [args...]"
  pack=$(readlink -f "$2"); data=$(readlink -f "$3"); shift 3
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  tar -xJf "$pack" -C "$work"
  root=$work/ppi-render-runtime
  env -i PATH=/usr/bin:/bin HOME="$work" LD_DEBUG=libs LD_DEBUG_OUTPUT="$work/ld" \
    "$root/ppi-render" "$data" -o "$work/check.png" --size 128 --frames 1 "$@"
  echo "libraries loaded from outside the pack:"
  cat "$work"/ld.* | sed -n 's/.*calling init: \(.*\)$/\1/p' \
    | sort -u | while read -r f; do
      case "$f" in "$root"/*) ;; *) echo "  $f" ;; esac
    done
  [ -s "$work/check.png" ] && echo "check: rendered $(wc -c < "$work/check.png") bytes of PNG"
  exit 0
fi

READERS=0; MESA=0
while [ $# -gt 0 ]; do
  case "$1" in
    --readers) READERS=1; shift ;;
    --mesa) MESA=1; shift ;;
    -*) die "unknown option $1" ;;
    *) break ;;
  esac
done
[ $# -eq 2 ] || die "usage: pack-runtime.sh [--readers] [--mesa] BUILD_DIR OUT.tar.xz"
BUILD=$(readlink -f "$1"); OUT=$2
[ -x "$BUILD/bin/ppi-render" ] || die "$BUILD/bin/ppi-render not built (make build)"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
STAGE=$TMP/ppi-render-runtime
mkdir -p "$STAGE/bin" "$STAGE/lib/fallback"
: > "$STAGE/.sources"

cp "$BUILD/bin/ppi-render" "$STAGE/bin/"
objects="$STAGE/bin/ppi-render"
if [ $READERS = 1 ]; then
  for m in libppiRenderPLOT3D.so libppiRenderExodus.so; do
    cp "$BUILD/lib/$m" "$STAGE/lib/"; objects="$objects $STAGE/lib/$m"
    echo "lib	$m	$BUILD/lib/$m" >> "$STAGE/.sources"
  done
fi
copy_deps lib $objects
# Loaded at run time (dlopen), so not in ldd: GLVND's libEGL.
egl=$(ldconfig -p | sed -n 's/.*libEGL.so.1 (libc6,x86-64) => //p' | head -1)
[ -n "$egl" ] || die "libEGL.so.1 not found (apt-get install libegl1)"
cp -L "$egl" "$STAGE/lib/fallback/libEGL.so.1"
echo "lib/fallback	libEGL.so.1	$egl" >> "$STAGE/.sources"
copy_deps lib "$egl"

if [ $MESA = 1 ]; then
  mkdir -p "$STAGE/lib/mesa/dri"
  for name in libOSMesa.so.8 libEGL_mesa.so.0 libglapi.so.0; do
    path=$(ldconfig -p | sed -n "s/.*$name (libc6,x86-64) => //p" | head -1)
    [ -n "$path" ] || die "$name not found (apt-get install libosmesa6 libegl-mesa0)"
    cp -L "$path" "$STAGE/lib/mesa/$name"; echo "lib/mesa	$name	$path" >> "$STAGE/.sources"
  done
  dri=$(dirname "$(ldconfig -p | sed -n 's/.*libEGL_mesa.so.0 (libc6,x86-64) => //p' | head -1)")/dri
  cp -L "$dri/swrast_dri.so" "$STAGE/lib/mesa/dri/"
  echo "lib/mesa/dri	swrast_dri.so	$dri/swrast_dri.so" >> "$STAGE/.sources"
  copy_deps lib/mesa "$STAGE/lib/mesa/libOSMesa.so.8" "$STAGE/lib/mesa/libEGL_mesa.so.0" \
    "$STAGE/lib/mesa/dri/swrast_dri.so"
  printf '{\n  "file_format_version" : "1.0.0",\n  "ICD" : { "library_path" : "libEGL_mesa.so.0" }\n}\n' \
    > "$STAGE/lib/mesa/50_mesa.json"
fi

cat > "$STAGE/ppi-render" <<'EOF'
#!/bin/sh
# ppi-render from this pack: its libraries first; lib/fallback only when the
# machine's own base libraries do not let it start; lib/mesa for llvmpipe.
here=$(cd "$(dirname "$0")" && pwd)
path=$here/lib
if ! LD_LIBRARY_PATH=$path "$here/bin/ppi-render" --help > /dev/null 2>&1; then
  path=$path:$here/lib/fallback
fi
if [ -d "$here/lib/mesa" ]; then
  path=$path:$here/lib/mesa
  export LIBGL_DRIVERS_PATH="${LIBGL_DRIVERS_PATH:-$here/lib/mesa/dri}"
  export PPI_OSMESA_LIBRARY="${PPI_OSMESA_LIBRARY:-$here/lib/mesa/libOSMesa.so.8}"
  export __EGL_VENDOR_LIBRARY_DIRS="${__EGL_VENDOR_LIBRARY_DIRS:-/etc/glvnd/egl_vendor.d:/usr/share/glvnd/egl_vendor.d}:$here/lib/mesa"
fi
export LD_LIBRARY_PATH="$path${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
exec "$here/bin/ppi-render" "$@"
EOF
chmod +x "$STAGE/ppi-render"

{
  echo "# folder	file	bytes	source"
  while IFS='	' read -r dir name src; do
    echo "$dir	$name	$(stat -c %s "$STAGE/$dir/$name")	$src"
  done < "$STAGE/.sources"
} > "$STAGE/LIBRARIES.txt"
rm "$STAGE/.sources"

mkdir -p "$(dirname "$OUT")"
tar -cJf "$OUT" -C "$TMP" ppi-render-runtime
for d in lib lib/fallback lib/mesa; do
  [ -d "$STAGE/$d" ] || continue
  n=$(find "$STAGE/$d" -maxdepth 1 -type f | wc -l)
  b=$(find "$STAGE/$d" -maxdepth 1 -type f -printf '%s\n' | awk '{s+=$1} END {printf "%.1f", s/1048576}')
  echo "$d: $n files, $b MiB"
done
echo "wrote $OUT: $(stat -c %s "$OUT" | awk '{printf "%.1f MiB", $1/1048576}') (tar -cJ)"
