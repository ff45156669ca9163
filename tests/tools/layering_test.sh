# The include graph of lib/ against the layers of ../shared/STYLE.md: every `#include "M/..."`
# of a module must be one of the edges below, so a new arrow (a stage reaching into another, a
# lower layer including a higher one, anything but csi-train including training code) fails
# here with the file that made it. Usage: layering_test.sh SOURCE_DIR
src=$1
cd "$src" || exit 1

# module: the modules it may include (besides itself)
allowed() {
  case $1 in
    core|math) echo "" ;;
    formats|mocap|charts) echo "core" ;;
    robot) echo "core math" ;;
    sim) echo "core robot" ;;
    features) echo "core formats math robot" ;;
    motion) echo "core formats math mocap robot" ;;
    env) echo "core features sim" ;;
    # robot/robot_paths.h (where a record's robot yaml lies) is read by the stages that load a
    # recorded robot: a model module, below them.
    policy) echo "core env features formats robot" ;;
    # Stages. rl measures as csi-match does (eval), command selects with lib/language, inspect
    # summarises .onnx files with lib/deploy's reader: the three stage-to-stage edges. deploy's
    # csi-sim2sim steps an exported policy in lib/env's worlds, as csi-rollout (policy) does.
    rl) echo "core env eval features formats policy robot" ;;
    command) echo "core env formats language policy" ;;
    inspect) echo "core deploy formats mocap motion robot" ;;
    deploy) echo "core env features formats policy robot" ;;
    eval) echo "charts core features formats robot" ;;
    report) echo "charts core features formats" ;;
    render) echo "charts core features formats math mocap motion robot" ;;
    retarget|skills) echo "core formats mocap motion robot" ;;
    language) echo "core formats" ;;
    *) echo "UNKNOWN" ;;
  esac
}

failures=0
for dir in lib/*/; do
  module=$(basename "$dir")
  ok=$(allowed "$module")
  if [ "$ok" = UNKNOWN ]; then
    echo "FAIL: lib/$module is not in the layering table of tests/tools/layering_test.sh"
    failures=$((failures + 1))
    continue
  fi
  while IFS=: read -r file included; do
    [ "$included" = "$module" ] && continue
    case " $ok " in *" $included "*) ;; *)
      echo "FAIL: $file includes $included/ (lib/$module may include: ${ok:-nothing of lib/})"
      failures=$((failures + 1)) ;;
    esac
  done < <(grep -rHoE '^#include "[a-z_]+/' "$dir" | sed -E 's/:#include "([a-z_]+)\//:\1/')
done

# Training code is csi-train's alone: no tool, benchmark or module but lib/rl includes it.
while IFS= read -r line; do
  case $line in
    tools/csi-train/*|bench/train_bench.cpp:*) ;;
    *) echo "FAIL: $line (training code is csi-train's: use lib/policy)"; failures=$((failures + 1)) ;;
  esac
done < <(grep -rHn '^#include "rl/' tools bench lib --include=*.cpp --include=*.h | grep -v '^lib/rl/')

if [ "$failures" -eq 0 ]; then echo "ok: the include graph follows the layers"; fi
exit $((failures > 0))
