#!/usr/bin/env bash
# Side by side: Pinocchio (native C++ and CppADCodeGen) and dyngen's generated code, on the UR5
# and the Panda (fingers locked), same machine, same run. Prints median ns per call and ratios.
#
#   bench/pinocchio/run.sh            # takes about 15 minutes on 2 cores, most of it compiling
#
# Installs Pinocchio into a virtual environment under target/ (pip install pin cmeel-eigen
# cmeel-cppad cmeel-cppadcodegen), dumps the models with Python, rebuilds them through the C++
# API in bench.cpp (the wheel's URDF parser crashes when called from -march=native code: an
# Eigen alignment ABI mismatch), and runs dyngen's criterion benches beside it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$root/target/pinocchio-bench"
mkdir -p "$build"
venv="$build/venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q pin cmeel-eigen cmeel-cppad cmeel-cppadcodegen
fi
prefix="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
"$venv/bin/python" "$here/dump_models.py" "$root/robots" > "$build/models.txt"
if [ ! -x "$build/bench" ] || [ "$here/bench.cpp" -nt "$build/bench" ]; then
  g++ -std=c++17 -O3 -march=native \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS \
    -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DPINOCCHIO_WITH_CPPADCG_SUPPORT -DPINOCCHIO_WITH_CPPAD_SUPPORT \
    -I"$prefix/include" -I"$prefix/include/eigen3" -c "$here/bench.cpp" -o "$build/bench.o"
  g++ "$build/bench.o" -o "$build/bench" -L"$prefix/lib" -lpinocchio_default -lcppad_lib -ldl \
    -Wl,-rpath,"$prefix/lib"
fi
# The generated libraries land in the working directory.
(cd "$build" && ./bench models.txt) > "$build/pinocchio.txt"
(cd "$root" && RUSTFLAGS="-C target-cpu=native" cargo bench -q -p generated-demo --bench dynamics -- 'ur5|panda' \
  --warm-up-time 1 --measurement-time 3 2>/dev/null) > "$build/dyngen.txt"
python3 "$here/table.py" "$build/pinocchio.txt" "$build/dyngen.txt"
