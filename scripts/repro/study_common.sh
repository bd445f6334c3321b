# Sourced by the resumable studies in scripts/repro/ (*_study.sh).
#
# study_deadline: prints the epoch second of the next NO_START_AFTER (HH:MM UTC) after
# now (a study may run past midnight), or nothing when NO_START_AFTER is unset.
study_deadline() {
  [ -n "${NO_START_AFTER:-}" ] || return 0
  local t
  t=$(date -u -d "$NO_START_AFTER" +%s) || { echo "NO_START_AFTER='$NO_START_AFTER' is not HH:MM" >&2; return 64; }
  [ "$t" -le "$(date -u +%s)" ] && t=$((t + 86400))
  echo "$t"
}
# study_skip NAME DEADLINE: true (0) when NAME does not match ONLY (an extended regex);
# exits the study once DEADLINE (from study_deadline) has passed.
study_skip() {
  [ -n "${ONLY:-}" ] && ! [[ "$1" =~ $ONLY ]] && return 0
  if [ -n "$2" ] && [ "$(date -u +%s)" -ge "$2" ]; then
    echo "stop: $(date -u +%H:%M) is after NO_START_AFTER=$NO_START_AFTER"
    exit 0
  fi
  return 1
}
