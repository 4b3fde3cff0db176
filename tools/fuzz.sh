#!/usr/bin/env bash
# Coverage-guided fuzzing of the input reader and validator with libFuzzer (clang 14, every library
# instrumented, AddressSanitizer + UndefinedBehaviorSanitizer), starting from the corpus of the
# shipped and test inputs (build-fuzz/tests/fuzz/work/corpus); the inputs libFuzzer finds
# interesting grow in build-fuzz/tests/fuzz/work/grown, findings land in .../findings/.
#   tools/fuzz.sh [SECONDS]      (default 600; prints libFuzzer's final statistics)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
bash tools/install-deps.sh --fuzz
if [ ! -f build-fuzz/build.ninja ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
        -DMESOFRAC_LIBFUZZER=ON -DMESOFRAC_SANITIZE=ON -DMESOFRAC_NATIVE=OFF -DMESOFRAC_BUILD_BENCHMARKS=OFF > build-fuzz-configure.log
fi
cmake --build build-fuzz -j2 --target fuzz_input_libfuzzer mesofrac
work=build-fuzz/tests/fuzz/work
mkdir -p "$work/grown" "$work/findings"
# The dictionary: every key of the schema, quoted, one per line.
/usr/bin/python3 - "$work/keys.dict" <<'PY'
import re, subprocess, sys
text = subprocess.run(["build-fuzz/bin/mesofrac", "--print-parameters"], capture_output=True, text=True).stdout
keys = sorted({m.group(1) for m in re.finditer(r"^\s*([A-Z][^:#]*):", text, re.M)} | {"mesofrac"})
open(sys.argv[1], "w").write("".join('"%s"\n' % k.replace('"', '\\"') for k in keys))
PY
cd "$work"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ../../../bin/fuzz_input_libfuzzer grown corpus -dict=keys.dict -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
  -artifact_prefix=findings/ -print_final_stats=1
