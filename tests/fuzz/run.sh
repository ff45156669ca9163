#!/usr/bin/env bash
# make fuzz: runs each libFuzzer target for SECONDS on a corpus seeded from the repository's
# own files (and ../shared/data when present), with a 2 s timeout per input and memory limits.
# A finding (crash, sanitizer report, timeout, allocation over the limit, a non-csi exception)
# fails the run and its input is kept in tests/fuzz/findings/; once fixed, move it to
# tests/fuzz/corpus/TARGET/ so that `make test` replays it.
# usage: run.sh BUILD_DIR SECONDS TARGET...
set -u
build=$1
seconds=$2
shift 2
src=$(cd "$(dirname "$0")/../.." && pwd)
shared="$src/../shared/data"
findings="$src/tests/fuzz/findings"
mkdir -p "$findings"

# The files each target starts from: the kept corpus, then what the repository ships.
seeds() {
  case $1 in
    artifact) find "$src/tests/formats/golden" -name '*.npz' ;;
    npy | zip) ;;
    # clips cut to 10 frames: assimp takes about a second on a 150 kB clip under the sanitizers
    bvh) find "$src/data/mocap" -name '*.bvh'; [ -d "$shared/mocap" ] && find "$shared/mocap" -name '*.bvh' | head -20 ;;
    # the smallest real FBX clips (binary, 300-400 kB) beside the kept ASCII seed
    fbx) [ -d "$shared/mocap" ] && find "$shared/mocap" -name '*.fbx' -size -400k | head -3 ;;
    keypoints) [ -d "$shared" ] && find "$shared" -path '*motion_imitation*' -name '*.txt' -size -64k | head -10 ;;
    # skeletons; each seed is one with the first 10 frames of its first motion (below)
    asf_amc) [ -d "$shared/mocap" ] && find "$shared/mocap" -name '*.asf' | head -3 ;;
    urdf) find "$src/data/robots" -name '*.urdf' ;;
    robot_yaml) find "$src/data/robots" -name '*.yaml' ;;
    map_yaml) find "$src/data/maps" -name '*.yaml' ;;
    manifest) find "$src/data/skills" -name '*.yaml' ;;
    frames_json) [ -d "$shared/reference" ] && find "$shared/reference" -name '*.txt' -size -64k | head -10 ;;
    config_yaml) find "$src/data/train" -name '*.yaml' ;;
    deploy_config) find "$src/models" -name 'policy.yaml' ;;
    command_script) find "$src/data/language" -name '*.tsv' ;;
    checkpoint_header | tokenizer | wordnet) ;;  # the kept seeds (corpus/TARGET)
  esac
}
# Each target's format words (TARGET.dict, where there is one) and the value tokens of
# values.dict in one file: libFuzzer takes one -dict.
dictionary() {
  local words
  case $1 in
    bvh) words=bvh.dict ;;
    urdf) words=xml.dict ;;
    robot_yaml | map_yaml | manifest | config_yaml | deploy_config) words=yaml.dict ;;
    artifact | frames_json | checkpoint_header | tokenizer) words=json.dict ;;
    *) words= ;;
  esac
  cat ${words:+"$src/tests/fuzz/$words"} "$src/tests/fuzz/values.dict" > "$build/fuzz_$1.dict"
  echo "-dict=$build/fuzz_$1.dict"
}
# assimp has no frame pointers: the fast unwinder stops at the zlib or libc frame it calls, and
# lsan.supp's libassimp.so line then misses its leaks; the slow one unwinds through it.
unwind() {
  case $1 in
    bvh | fbx) echo ":fast_unwind_on_malloc=0" ;;
  esac
}

failed=()
for target in "$@"; do
  corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  cp "$src/tests/fuzz/corpus/$target"/* "$corpus"/ 2>/dev/null
  seeds "$target" | while read -r f; do
    if [ "$target" = bvh ]; then  # the hierarchy and the first 10 frames
      awk 'n && ++n > 11 {exit} /^Frames:/ {print "Frames: 10"; next} {print} /^Frame Time:/ {n = 1}' "$f" \
        > "$corpus/seed_$(basename "$f")"
    elif [ "$target" = asf_amc ]; then  # the skeleton, a NUL, the first 10 frames of its motion
      amc=$(ls "${f%.asf}"_*.amc 2>/dev/null | head -1)
      { cat "$f"; printf '\0'; [ -n "$amc" ] && awk '/^[0-9]+$/ && $1 > 10 {exit} {print}' "$amc"; } \
        > "$corpus/seed_$(basename "$f")"
    else
      cp "$f" "$corpus/seed_$(basename "$f")"
    fi
  done
  echo "== fuzz_$target: $(ls "$corpus" | wc -l) seeds, $seconds s"
  # ASan's leak check stays on; UBSan halts on the first report (-fno-sanitize-recover).
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1$(unwind "$target") LSAN_OPTIONS="suppressions=$src/tests/fuzz/lsan.supp" \
    TMPDIR="$build" \
    "$build/tests/fuzz/fuzz_$target" "$corpus" $(dictionary "$target") -max_total_time="$seconds" -timeout=2 \
    -rss_limit_mb=2048 -malloc_limit_mb=1024 -artifact_prefix="$findings/$target-" -print_final_stats=1 \
    > "$build/fuzz_$target.log" 2>&1
  code=$?
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^stat::new_units_added" "$build/fuzz_$target.log" |
    tr '\n' ' '
  echo
  if [ "$code" -ne 0 ]; then
    failed+=("$target")
    grep -E "ERROR|finding|SUMMARY|Test unit written" "$build/fuzz_$target.log" | head -5
  fi
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "findings in: ${failed[*]} (inputs in $findings; logs $build/fuzz_TARGET.log)"
  exit 1
fi
echo "no findings"
