#!/usr/bin/env bash
# Installs duet's build and test dependencies from the Debian archive (Debian 12, root).
set -euo pipefail
packages=(
  g++ cmake make pkg-config   # toolchain
  libeigen3-dev               # 2-D vector algebra in the cell model
  nlohmann-json3-dev          # instance, plan and problem files
  libcli11-dev                # the duet command line
  catch2                      # the test suite (Catch2 v2)
  coinor-libcbc-dev coinor-libcgl-dev coinor-libclp-dev coinor-libosi-dev  # MILP, LP, cuts
  libnlopt-cxx-dev            # duet layout: the global stage (DIRECT-L, CRS2, ISRES) and SLSQP
  coinor-libipopt-dev         # duet layout: the fixed-sequence NLP (interior point)
  clang libclang-rt-14-dev    # the fuzz targets (scripts/fuzz.sh): clang++ and libFuzzer, ASan, UBSan
  parallel                    # duet sweep local: GNU parallel runs the jobs (one machine or over ssh)
  slurm-wlm munge             # duet sweep slurm: sbatch arrays; the tests' one-node cluster (scripts/slurm_local.sh)
  python3                     # scripts/check_mtsplib.py (and its test), scripts/bench_relation.sh
  libglpk-dev                 # scripts/recheck/mtsp_glpk: GLPK re-checks branch-and-cut optima
  git                         # the docs check (scripts/check_docs.py): table stamps against history
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi
