#!/bin/sh
# startup-times.sh [BUILD_DIR] — whole-process start-up times, medians of hyperfine runs (`make startup`):
#   version   `coart --version`: the process alone (its shared libraries loaded and relocated, static initialisers)
#   align     `coart align PHOTO`: dlib's detector and landmark model loaded, one face found and fitted, one frame
#             written — the landmark path's time to its first frame
#   analyze   `coart analyze` of one frame with an actor trained on dlib landmarks: project opened, model loaded,
#             aligner made, one frame analysed (needs ../shared/data/real/single_face.mp4 to train the actor:
#             development checkouts only; skipped elsewhere)
#   video     the same `coart analyze` of a one-frame H.264 clip (the clip's first frame, made with ffmpeg): the
#             video reader loaded, the file opened and its first frame decoded — a video's time to its first frame
#   studio    `coart-studio --screenshot`: the studio's window made, shown (off screen) and grabbed, and the process
#             ended
# Each runs with a warm cache folder (XDG_CACHE_HOME of its own, filled by one run first), as every run after a
# user's first does.
set -eu
build=${1:-build}
bin=$(cd "$build/bin" && pwd)
here=$(cd "$(dirname "$0")/../.." && pwd)
photo=/usr/share/doc/libdlib19.1/examples/faces/2008_002506.jpg
clip=$here/../shared/data/real/single_face.mp4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"
runs=${RUNS:-10}

hyperfine --style basic -N --warmup 2 --runs "$runs" --export-json "$work/version.json" \
  -n version "$bin/coart --version"

"$bin/coart" align "$photo" --out "$work/warm" > /dev/null
hyperfine --style basic -N --warmup 1 --runs "$runs" --export-json "$work/align.json" \
  -n align "$bin/coart align $photo --out $work/align"

if [ -f "$clip" ]; then
  "$bin/coart" session new --actor real --out "$work/session" > /dev/null
  "$bin/coart" session add "$work/session" --gesture neutral --video "$clip" --range 0:11 > /dev/null
  "$bin/coart" session add "$work/session" --gesture smile --video "$clip" --range 12:45 > /dev/null
  "$bin/coart" new "$work/p.coart" > /dev/null
  "$bin/coart" train "$work/p.coart" --actor real --session "$work/session/manifest.json" --aligner landmarks \
    --folds 0 > /dev/null
  hyperfine --style basic -N --warmup 1 --runs "$runs" --export-json "$work/analyze.json" \
    -n analyze "$bin/coart analyze $work/p.coart --actor real $photo --out $work/c.csv"
  ffmpeg -hide_banner -loglevel error -y -i "$clip" -frames:v 1 -an -c:v libx264 "$work/one.mp4"
  "$bin/coart" analyze "$work/p.coart" --actor real "$work/one.mp4" --out "$work/v.csv" > /dev/null
  hyperfine --style basic -N --warmup 1 --runs "$runs" --export-json "$work/video.json" \
    -n video "$bin/coart analyze $work/p.coart --actor real $work/one.mp4 --out $work/v.csv"
else
  echo "analyze: skipped ($clip not found: development checkouts only)"
fi

if [ -x "$bin/coart-studio" ]; then
  QT_QPA_PLATFORM=offscreen hyperfine --style basic -N --warmup 1 --runs "$runs" --export-json "$work/studio.json" \
    -n studio "$bin/coart-studio --screenshot $work/studio.png"
else
  echo "studio: skipped ($bin/coart-studio not built)"
fi

for f in "$work"/version.json "$work"/align.json "$work"/analyze.json "$work"/video.json "$work"/studio.json; do
  [ -f "$f" ] || continue
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"][0]; print("%-8s median %.3f s (min %.3f, max %.3f, CPU %.3f s, %d runs)" % (r["command"], r["median"], r["min"], r["max"], r["user"] + r["system"], len(r["times"])))' "$f"
done
studio_libs="not built"
[ -x "$bin/coart-studio" ] && studio_libs=$(ldd "$bin/coart-studio" | wc -l)
echo "shared libraries at start: coart $(ldd "$bin/coart" | wc -l), coart-studio $studio_libs; load average $(cut -d' ' -f1-3 /proc/loadavg)"
