#!/usr/bin/env bash
# Contacts side by side: Pinocchio's native constraintDynamics, impulseDynamics and their
# derivatives (contacts.cpp; its code generation cannot produce these, pinocchio#2121) and
# dyngen's contact functions (generated-demo/benches/contacts.rs), on solo12 with its four feet
# as points and the Talos humanoid with both soles as surfaces, every contact active, both on a
# free flyer without friction; same machine, same run. Prints median ns per call and ratios.
#
#   bench/pinocchio/contacts.sh                # about 10 minutes on 2 cores, most of it rustc
#   MARCH=x86-64-v3 bench/pinocchio/contacts.sh # both sides for AVX2 and FMA without AVX-512
#
# Installs Pinocchio and example-robot-data into a virtual environment under target/ (pip install
# pin cmeel-eigen example-robot-data).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
march="${MARCH:-native}"
cpu="$(grep -m1 '^model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
has() { grep -m1 '^flags' /proc/cpuinfo | grep -qw "$1" && echo yes || echo no; }
echo "CPU: $cpu, $(nproc) cores; AVX-512: $(has avx512f), AVX2: $(has avx2), FMA: $(has fma); built for: $march"
shared="$root/target/pinocchio-contacts"
build="$shared/$march"
mkdir -p "$build"
venv="$shared/venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q pin cmeel-eigen example-robot-data
fi
prefix="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
erd="$prefix/share/example-robot-data/robots"
# The Talos URDF is under CC BY-NC-ND: the bench's macro reads this copy.
mkdir -p "$root/target/pinocchio-bench"
cp "$erd/talos_data/robots/talos_reduced.urdf" "$root/target/pinocchio-bench/talos_reduced.urdf"
(cd "$here" && "$venv/bin/python" dump_contacts.py "$root" "$erd") > "$build/models.txt"
if [ ! -x "$build/contacts" ] || [ "$here/contacts.cpp" -nt "$build/contacts" ] || [ "$here/models.hpp" -nt "$build/contacts" ]; then
  g++ -std=c++17 -O3 -march="$march" -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
    -I"$prefix/include" -I"$prefix/include/eigen3" "$here/contacts.cpp" -o "$build/contacts" \
    -L"$prefix/lib" -lpinocchio_default -Wl,-rpath,"$prefix/lib"
fi
"$build/contacts" "$build/models.txt" > "$build/pinocchio.txt"
(cd "$root" && RUSTFLAGS="-C target-cpu=$march" CARGO_TARGET_DIR="$root/target/bench-$march" cargo bench -q -p generated-demo \
  --features tree-bench --bench contacts -- --warm-up-time 1 --measurement-time 3 2>/dev/null) > "$build/dyngen.txt"
python3 "$here/table.py" "$build/pinocchio.txt" "$build/dyngen.txt"
