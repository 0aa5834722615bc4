#!/bin/bash
# run-fuzz.sh — run one fuzz target for a while from seed corpora: run-fuzz.sh TARGET SECONDS SEED_DIR...
# New inputs go to a scratch corpus (CORPUS, or a temporary directory), crash
# reproducers to ARTIFACTS (default: the current directory). The exit status is
# the fuzzer's: 0 when nothing was found. Extra libFuzzer flags: FUZZ_FLAGS.
set -euo pipefail
target=$1 seconds=$2
shift 2
scratch=${CORPUS:-}
if [ -z "$scratch" ]; then
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
fi
mkdir -p "$scratch" "${ARTIFACTS:-.}"
seeds=()
for d in "$@"; do [ -d "$d" ] && seeds+=("$d"); done
# -close_fd_mask=1: what the evaluated programs print is not wanted
exec "$target" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=4096 \
  -close_fd_mask=1 -print_final_stats=1 -artifact_prefix="${ARTIFACTS:-.}/" ${FUZZ_FLAGS:-} \
  "$scratch" "${seeds[@]}" </dev/null
