#!/usr/bin/env bash
# The triaxial friction-limit study: scripts/repro/triaxial_study.sh friction-limit.
#   scripts/repro/triaxial_friction_limit.sh [BIN [OUT]]
exec "$(dirname "$0")/triaxial_study.sh" friction-limit "$@"
