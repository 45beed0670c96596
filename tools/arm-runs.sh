# Sourced by the study scripts (tools/cpnc-arms.sh, tools/generalisation-study.sh), with BIN and OUT set.
# stamp WHAT: appends "WHAT SECONDS" (the Unix time) to OUT/times.txt.
stamp() { echo "$1 $(date +%s)" >> "$OUT/times.txt"; }
# train RUN LABEL ARGS...: trains a run folder with `evonav evolve ARGS... --out RUN --quiet`, resumes it from its
# checkpoint when it was interrupted, or keeps it when it finished (its manifest.json); stamps "start LABEL" and
# "end LABEL" around the work.
train() {
  local run=$1 label=$2
  shift 2
  [ -f "$run/manifest.json" ] && return 0
  stamp "start $label"
  if [ -f "$run/checkpoint.json" ]; then
    "$BIN" evolve --resume "$run" --quiet
  else
    rm -rf "$run"
    mkdir -p "$(dirname "$run")"
    "$BIN" evolve "$@" --out "$run" --quiet
  fi
  stamp "end $label"
}
