#!/usr/bin/env bash
# Installs lagea's Debian 12 dependencies, builds it in Release mode, and (unless --build-only)
# runs the main job on the built-in defaults. --with-slurm also installs Slurm and munge, which
# the Slurm launcher's test starts as a single-node cluster (tests/cli/slurm_sweep_test.sh; CI).
#   bash scripts/setup.sh [--build-only] [--with-slurm]
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=0
with_slurm=0
for arg in "$@"; do
  case $arg in
    --build-only) build_only=1 ;;
    --with-slurm) with_slurm=1 ;;
    *) echo "setup.sh: unknown option $arg (expected --build-only, --with-slurm)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config ccache git
  libmujoco-dev libegl-dev libosmesa6-dev libgl-dev
  libtorch-dev libopenblas0-openmp libdnnl-dev python3-torch
  nlohmann-json3-dev libcli11-dev libfmt-dev libspdlog-dev libpng-dev libgif-dev
  libcpp-httplib-dev libeigen3-dev libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev
  clang libclang-rt-14-dev clang-format-14
  libprotobuf-dev protobuf-compiler python3-protobuf gnuplot-nox
)
if [ "$with_slurm" -eq 1 ]; then packages+=(slurm-wlm munge); fi
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# libtorch uses whatever libblas.so.3 the alternatives system selects; the reference BLAS makes
# SAC ~16x slower, so select OpenBLAS (OpenMP flavour) explicitly.
arch_dir=/usr/lib/x86_64-linux-gnu
if [ -e "$arch_dir/openblas-openmp/libblas.so.3" ]; then
  $sudo update-alternatives --set libblas.so.3-x86_64-linux-gnu "$arch_dir/openblas-openmp/libblas.so.3" >/dev/null
  $sudo update-alternatives --set liblapack.so.3-x86_64-linux-gnu "$arch_dir/openblas-openmp/liblapack.so.3" >/dev/null
fi

echo "== building (Release) in build/"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"

if [ "$build_only" -eq 1 ]; then exit 0; fi

echo "== main job on the built-in defaults"
bash scripts/main_job.sh
