#!/usr/bin/env bash
# The study runner is resumable (issue 9): a study killed with SIGKILL in the middle of a
# trial, then run again with the same command, ends with results tables (and session logs)
# byte for byte equal to an uninterrupted run's. Real trials (MuJoCo, session, simulated
# participants), a small protocol: 2 participants x the two training trials.
#   study_resume.sh path/to/bodyfollow
set -euo pipefail
bodyfollow=${1:?usage: study_resume.sh path/to/bodyfollow}
work=$(mktemp -d)
runner=
trap '[ -n "$runner" ] && kill -9 $runner 2>/dev/null; rm -rf "$work"' EXIT
args=(study --participants 2 --phases training --seed 7 --quiet)

"$bodyfollow" "${args[@]}" --jobs 2 --out "$work/straight" > "$work/straight.txt"

# One trial at a time, killed while its second trial runs (a partial log on disk).
"$bodyfollow" "${args[@]}" --jobs 1 --out "$work/resumed" > "$work/killed.txt" 2>&1 &
runner=$!
# Kill when a trial after the first is under way: its log is on disk but its result is not.
# (A fixed delay after the first result raced the trials, which take about a second each.)
count() { (find "$work/resumed/$1" -name "$2" 2>/dev/null || true) | wc -l; }
under_way() {
  local done logs
  done=$(count trials '*.json')
  logs=$(count logs '*.bflog')
  [ "$done" -ge 1 ] && [ "$logs" -gt "$done" ]
}
found=
for _ in $(seq 1 6000); do
  if under_way; then
    sleep 0.2  # some ticks into it
    if under_way; then found=1; break; fi
  fi
  sleep 0.05
done
[ -n "$found" ] || { echo "no second trial under way in 300 s"; kill -9 $runner; exit 1; }
kill -9 $runner
wait $runner 2>/dev/null || true
runner=
sleep 0.5  # the trial's child dies with its parent (PR_SET_PDEATHSIG)
done_before=$(find "$work/resumed/trials" -name '*.json' | wc -l)
logs_before=$(find "$work/resumed/logs" -name '*.bflog' | wc -l)
echo "killed with $done_before trial(s) done and $logs_before log(s) on disk"
[ "$done_before" -lt 4 ] || { echo "the kill came too late to test a resume"; exit 1; }
[ "$logs_before" -gt "$done_before" ] || { echo "no trial was cut short by the kill"; exit 1; }
[ ! -e "$work/resumed/trials.csv" ] || { echo "a killed run wrote the final table"; exit 1; }

"$bodyfollow" "${args[@]}" --jobs 2 --out "$work/resumed" > "$work/resumed.txt"
grep -q "resumed: $done_before trials were already done" "$work/resumed.txt" \
  || { cat "$work/resumed.txt"; echo "the resumed run did not keep the finished trials"; exit 1; }

for f in trials.csv subtasks.csv participants.csv; do
  cmp "$work/straight/$f" "$work/resumed/$f" || { echo "$f differs after the resume"; exit 1; }
done
for log in "$work"/straight/logs/*.bflog; do
  cmp "$log" "$work/resumed/logs/$(basename "$log")" \
    || { echo "$(basename "$log") differs after the resume"; exit 1; }
done
rows=$(($(wc -l < "$work/straight/trials.csv") - 1))
[ "$rows" -eq 4 ] || { echo "trials.csv has $rows rows, expected 4"; exit 1; }
echo "resumed study equals the uninterrupted one: trials.csv ($rows rows), subtasks.csv, participants.csv, logs"
