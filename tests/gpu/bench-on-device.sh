#!/usr/bin/env bash
# reel's build benchmarks on a machine with an NVIDIA GPU and no package registry (issue 8,
# "A GPU run"). The NVIDIA OpenCL driver is reached through a carried ocl-icd loader; the
# benchmark binary is the minimal reel-bench-gpu (renderer/cli/bench_gpu_main.cpp), not
# `reel`: reel links OpenImageIO, yaml-cpp, Embree and TBB, whose ldd closure on Debian 12
# is about 260 shared libraries and 400 MB, far over what a device call can carry (64 MiB).
# reel-bench-gpu, built with -DREEL_WITH_EMBREE=OFF, needs libOpenCL.so.1 (from the carried
# loader), glibc, and libtinygltf, libtinyobjloader, libstb plus the libstdc++/libgcc_s they
# link (all copied by --prepare, about 4 MB; the binary's own C++ runtime is static). The
# copied libstdc++ is Debian 12's: it needs glibc >= 2.34 on the GPU machine.
#
# Here, once, in the project checkout (needs apt-get download and a build; the .device/
# folder is git-ignored through .git/info/exclude):
#   bash tests/gpu/bench-on-device.sh --prepare
# On the device (the run tool): carry [".device"], command:
#   bash tests/gpu/bench-on-device.sh
# It writes to $OUT: scale.csv (gpu builder, 100K..8M triangles), build.csv and
# build_levels.csv (builtin:demo, every frame), machine.csv (measured copy bandwidth and
# launch latency of the GPU), model/gpu_model.csv (the time model against the measured build
# at 1M triangles), overlap/ (the 1M build with and without overlapped levels, alternating),
# gpu.txt (nvidia-smi, clinfo). Back here:
#   ./build/renderer/reel bench report <fetched folder>
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
dev="$repo/.device"

if [ "${1:-}" = "--prepare" ]; then
    mkdir -p "$dev/reel/lib"
    grep -qx '/.device/' "$repo/.git/info/exclude" 2>/dev/null || echo '/.device/' >>"$repo/.git/info/exclude"
    cp "$repo/../shared/device/opencl-probe.sh" "$dev/"
    (cd "$dev" && rm -f ./*.deb && apt-get download ocl-icd-libopencl1 clinfo)
    cmake -S "$repo" -B "$repo/build-gpu" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DREEL_WITH_EMBREE=OFF -DREEL_BUILD_TESTS=OFF >/dev/null
    cmake --build "$repo/build-gpu" -j2 --target reel-bench-gpu
    cp "$repo/build-gpu/renderer/reel-bench-gpu" "$dev/reel/"
    strip "$dev/reel/reel-bench-gpu"
    # Every shared library but glibc's own and the OpenCL loader (the carried ocl-icd one
    # must win, it is what finds NVIDIA's ICD).
    rm -f "$dev/reel/lib/"*
    ldd "$dev/reel/reel-bench-gpu" | awk '/=>/ {print $3}' |
        grep -vE '/(libc|libm|libdl|librt|libpthread|ld-linux[^/]*|libOpenCL)\.so' |
        while read -r lib; do cp -L "$lib" "$dev/reel/lib/"; done
    echo "carried libraries:"; ls "$dev/reel/lib"
    du -sh "$dev"
    exit 0
fi

: "${OUT:?set OUT to the folder the results go to}"
[ -x "$dev/reel/reel-bench-gpu" ] || { echo "error: run --prepare first (no $dev/reel)" >&2; exit 1; }
{ echo "== probe"; bash "$dev/opencl-probe.sh" || true; } >"$OUT/gpu.txt" 2>&1
# shellcheck source=/dev/null
. "$dev/opencl-env.sh"
export LD_LIBRARY_PATH="$dev/reel/lib:${LD_LIBRARY_PATH:-}"
bench="$dev/reel/reel-bench-gpu"
cat "$OUT/gpu.txt"
# Fail fast (and say why) when the loader or a library is missing.
ldd "$bench" | grep 'not found' && { echo "error: unresolved libraries" >&2; exit 1; }

timeout 300 "$bench" bench scale --builders gpu --device gpu --repeat 3 \
    --sizes 100000,250000,500000,1000000,2000000,4000000,8000000 --out "$OUT"
timeout 200 "$bench" bench build builtin:demo --device gpu --repeat 3 --out "$OUT"
# The GPU time model's prediction beside the measured build at 1M triangles, one row:
# model/gpu_model.csv (predicted_ms against measured_ms; renderer/bench/gpu_time_model.h).
timeout 100 "$bench" bench build builtin:sphere-field:n=1000000 --device gpu --repeat 5 \
    --gpu-model h100-sxm --out "$OUT/model"
# Levels queued while the level above runs (the GPU default) against waiting for each level's
# counts, alternating, at 1M triangles: overlap/{on,off}-{1,2}/build.csv.
for round in 1 2; do
    for mode in on off; do
        REEL_OVERLAP_LEVELS=$([ $mode = on ] && echo 1 || echo 0) timeout 60 "$bench" bench build \
            builtin:sphere-field:n=1000000 --device gpu --repeat 5 --out "$OUT/overlap/$mode-$round"
    done
done
ls -l "$OUT"
