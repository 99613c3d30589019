#!/usr/bin/env bash
# Side by side: Pinocchio (native C++ and CppADCodeGen) and dyngen's generated code, on the UR5
# and the Panda (fingers locked), on two fixed-base trees, the Allegro hand (16 joints) and the
# Talos humanoid (talos_reduced, 32 joints), and on two free flyers, the quadruped solo12 and the
# Talos (solo12_floating, talos_floating); same machine, same run. Prints median ns per call and
# ratios.
#
#   bench/pinocchio/run.sh            # the first run took 50 minutes on 2 cores, later ones 20:
#                                     # Pinocchio's templates, then its code generation (minutes
#                                     # per function on the Talos humanoid)
#   ROBOTS="solo12_floating talos_floating" bench/pinocchio/run.sh
#                                     # the named robots only (ur5 panda allegro talos
#                                     # solo12_floating talos_floating)
#   (cd target/pinocchio-bench/native && REUSE=1 ./bench models.txt)
#                                     # Pinocchio's side again, quietly, loading the generated
#                                     # libraries the last run left instead of regenerating them
#   MARCH=x86-64-v3 bench/pinocchio/run.sh
#                                     # both sides built for AVX2 and FMA without AVX-512 (g++
#                                     # -march, gcc for the generated code, rustc -C target-cpu):
#                                     # an AVX-512 machine's AVX2 figures
#
# It prints the CPU first (the model name, and whether it has AVX-512, as /proc/cpuinfo says)
# and the target the code was built for: figures are only comparable on one CPU and target.
#
# Installs Pinocchio and example-robot-data into a virtual environment under target/ (pip install
# pin cmeel-eigen cmeel-cppad cmeel-cppadcodegen example-robot-data), dumps the models with Python, rebuilds them through the C++
# API in bench.cpp (the wheel's URDF parser crashes when called from -march=native code: an
# Eigen alignment ABI mismatch), and runs dyngen's criterion benches beside it.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
march="${MARCH:-native}"
export MARCH="$march"
cpu="$(grep -m1 '^model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
has() { grep -m1 '^flags' /proc/cpuinfo | grep -qw "$1" && echo yes || echo no; }
echo "CPU: $cpu, $(nproc) cores; AVX-512: $(has avx512f), AVX2: $(has avx2), FMA: $(has fma); built for: $march"
# The venv and the robots' copies are shared; the binaries, the generated code's libraries and
# the figures are per target.
shared="$root/target/pinocchio-bench"
build="$shared/$march"
mkdir -p "$build"
venv="$shared/venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q pin cmeel-eigen cmeel-cppad cmeel-cppadcodegen
fi
prefix="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
erd="$prefix/share/example-robot-data/robots"
if [ ! -d "$erd" ]; then
  "$venv/bin/pip" install -q example-robot-data
fi
# The Talos URDF is under CC BY-NC-ND, so the project does not ship it: the tree bench's macro
# reads this copy (generated-demo/benches/trees.rs).
cp "$erd/talos_data/robots/talos_reduced.urdf" "$shared/talos_reduced.urdf"
# shellcheck disable=SC2086 # ROBOTS is a list of names.
"$venv/bin/python" "$here/dump_models.py" "$root" "$erd" ${ROBOTS:-} > "$build/models.txt"
# The criterion groups of the chosen robots (all by default), and the frictionless Talos beside
# the floating one.
groups="^($(echo "${ROBOTS:-ur5 panda allegro talos solo12_floating talos_floating}" | tr -s ' ' '|'))(_frictionless)?/"
if [ ! -x "$build/bench" ] || [ "$here/bench.cpp" -nt "$build/bench" ]; then
  g++ -std=c++17 -O3 -march="$march" \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS \
    -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DPINOCCHIO_WITH_CPPADCG_SUPPORT -DPINOCCHIO_WITH_CPPAD_SUPPORT \
    -I"$prefix/include" -I"$prefix/include/eigen3" -c "$here/bench.cpp" -o "$build/bench.o"
  g++ "$build/bench.o" -o "$build/bench" -L"$prefix/lib" -lpinocchio_default -lcppad_lib -ldl \
    -Wl,-rpath,"$prefix/lib"
fi
# The generated libraries land in the working directory.
(cd "$build" && ./bench models.txt) > "$build/pinocchio.txt" 2> "$build/pinocchio-codegen-times.txt"
: > "$build/dyngen.txt"
for bench in dynamics trees floating; do
  (cd "$root" && RUSTFLAGS="-C target-cpu=$march" CARGO_TARGET_DIR="$root/target/bench-$march" cargo bench -q -p generated-demo \
    --features tree-bench --bench "$bench" -- "$groups" --warm-up-time 1 --measurement-time 3 2>/dev/null) >> "$build/dyngen.txt"
done
python3 "$here/table.py" "$build/pinocchio.txt" "$build/dyngen.txt"
