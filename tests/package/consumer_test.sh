#!/usr/bin/env bash
# The C++ package: `cmake --install` into a temporary prefix, then a project of its own finds it
# with find_package(ndrl), links ndrl::ndrl, builds and runs.
set -u
build="$1"; root="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "install"; }
for f in include/ndrl/envs/registry.hpp include/ndrl/dynamics/transition_model.hpp lib/cmake/ndrl/ndrlConfig.cmake \
         lib/cmake/ndrl/ndrlConfigVersion.cmake lib/libndrl_torch.a bin/ndrl share/ndrl/assets; do
  [ -e "$tmp/prefix/$f" ] || fail "the install lacks $f"
done
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root/tests/package/consumer" -B "$tmp/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" "${launcher[@]}" >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; fail "configure the consumer"; }
cmake --build "$tmp/build" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "build the consumer"; }
out=$(NDRL_DATA_DIR="$tmp/prefix/share/ndrl" "$tmp/build/app") || fail "the consumer exited non-zero: $out"
case "$out" in
  "obs 12 reward "*) echo "consumer project: $out" ;;
  *) fail "the consumer printed '$out'" ;;
esac
