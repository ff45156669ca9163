#!/usr/bin/env bash
# Installs every Debian package csi needs to build, test and run (Debian 12, as root).
# Idempotent: packages already present are skipped by apt; safe to call from make and CI.
# --fuzz adds what `make fuzz` needs.
set -euo pipefail

packages=(
  # toolchain
  build-essential make cmake pkg-config git
  # lib/core, lib/formats
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev zlib1g-dev libssl-dev
  # lib/math
  libeigen3-dev libsuitesparse-dev
  # lib/robot, lib/mocap
  liburdfdom-dev libtinyxml-dev libassimp-dev
  # lib/sim: Bullet trains; MuJoCo is the second simulator exported policies are checked in
  libbullet-dev libmujoco-dev
  # libtorch falls back to netlib reference BLAS (6x slower) unless OpenBLAS is installed.
  libopenblas0-openmp
  # csi-match / csi-apd: Eigen's products through the system BLAS (libblas.so, cblas.h)
  libblas-dev
  # lib/rl: the networks (CPU libtorch; a CUDA build of libtorch works the same), and
  # data-parallel training across processes and machines (mpirun -np N csi-train)
  libtorch-dev libopenmpi-dev openmpi-bin
  # tests: GoogleTest; numpy interop tests read and write our .npz files from Python
  libgtest-dev python3-numpy
  # lib/render: images and videos (FFmpeg backend)
  libopencv-dev
  # lib/language: WordNet 3.0 for the built-in entailment backend; the tests export tiny
  # TorchScript NLI models with Debian's PyTorch (the same 1.13 as libtorch)
  wordnet-base python3-torch
  # lib/deploy (csi-export): ONNX graphs through onnx.proto; the tests check them with
  # python3-onnx's checker and run them with OpenCV's DNN module (in libopencv-dev); the deploy
  # config is read from Python (scripts/check-export-drive.py) with python3-yaml
  libonnx-dev python3-onnx python3-yaml
)
# make fuzz (--fuzz): clang with libFuzzer and the sanitizer runtimes (compiler-rt)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: error: missing packages: ${missing[*]}" >&2
  echo "hint: run as root, or: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
