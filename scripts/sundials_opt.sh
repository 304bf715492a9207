#!/bin/sh
# sundials_opt.sh -- build Debian's own SUNDIALS source package, optimized and
# with KLU, into a local prefix (make sundials-opt; docs/performance.md says why).
#
#   scripts/sundials_opt.sh DIR     source in DIR/src, build in DIR/build,
#                                   install in DIR/prefix (DIR is git-ignored)
#
# Debian's libsundials 6.4.1 is built by debian/rules with
# -DCMAKE_C_FLAGS=-fcommon, which replaces the distribution's -O2: the
# packaged library is -O0 code.  This script takes the same source package
# (apt's source download, with a temporary sources list and state directory
# under DIR, so the system's apt configuration is not touched), and builds
# it with cmake in Release mode (-O3 -DNDEBUG) with KLU from SuiteSparse.
set -eu
DIR=${1:?usage: sundials_opt.sh DIR}
mkdir -p "$DIR"
DIR=$(cd "$DIR" && pwd)
VERSION=6.4.1
if [ -f "$DIR/prefix/lib/libsundials_idas.so" ] || [ -f "$DIR/prefix/lib64/libsundials_idas.so" ]; then
  echo "sundials-opt: $DIR/prefix already holds a build (remove $DIR to rebuild)"
  exit 0
fi

# 1. the source package, through apt with a private sources list and state
APT="$DIR/apt"
mkdir -p "$APT/lists/partial" "$APT/cache/archives/partial" "$DIR/src"
# the mirror the system already uses for binary packages, as deb-src
MIRROR=$(sed -n 's/^URIs: *\(http[^ ]*debian\)$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n 1)
[ -n "$MIRROR" ] || MIRROR=$(sed -n 's/^deb \(http[^ ]*debian\) .*/\1/p' /etc/apt/sources.list 2>/dev/null | head -n 1)
[ -n "$MIRROR" ] || MIRROR=http://deb.debian.org/debian
SUITE=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] $MIRROR $SUITE main" > "$APT/sources.list"
APTOPT="-o Dir::Etc::sourcelist=$APT/sources.list -o Dir::Etc::sourceparts=- \
 -o Dir::State::Lists=$APT/lists -o Dir::Cache=$APT/cache -o Dir::State::status=/var/lib/dpkg/status \
 -o Debug::NoLocking=1 -o APT::Sandbox::User=$(id -un)"
if ! ls "$DIR"/src/sundials-$VERSION*/CMakeLists.txt >/dev/null 2>&1; then
  # shellcheck disable=SC2086
  apt-get $APTOPT update
  # shellcheck disable=SC2086
  (cd "$DIR/src" && apt-get $APTOPT source sundials)
fi
SRC=$(ls -d "$DIR"/src/sundials-$VERSION*/ | head -n 1)
[ -f "$SRC/CMakeLists.txt" ] || { echo "sundials-opt: no source tree under $DIR/src" >&2; exit 1; }

# 2. cmake, Release, KLU, the same solver set gallop links
cmake -S "$SRC" -B "$DIR/build" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS_RELEASE="-O3 -DNDEBUG" -DCMAKE_C_FLAGS="-fcommon" \
  -DCMAKE_INSTALL_PREFIX="$DIR/prefix" -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_SHARED_LIBS=ON -DBUILD_STATIC_LIBS=OFF \
  -DBUILD_IDA=OFF -DBUILD_IDAS=ON -DBUILD_CVODE=ON -DBUILD_CVODES=OFF -DBUILD_ARKODE=ON -DBUILD_KINSOL=ON \
  -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_INSTALL=OFF \
  -DENABLE_KLU=ON -DKLU_INCLUDE_DIR=/usr/include/suitesparse -DKLU_LIBRARY_DIR=/usr/lib/x86_64-linux-gnu \
  -DSUNDIALS_INDEX_SIZE=64
cmake --build "$DIR/build" -j "${JOBS:-2}"
cmake --install "$DIR/build"
echo "sundials-opt: installed in $DIR/prefix (build with: make SUNDIALS_DIR=$DIR/prefix)"
