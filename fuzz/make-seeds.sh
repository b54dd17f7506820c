#!/bin/sh
# make-seeds.sh COART LAYERED_SEEDS OUT — the seed corpus of every fuzz target, made by the program itself:
# OUT/TARGET/* for each target of fuzz/FuzzReaders.h. COART is a normal (uninstrumented) build's `coart`, so this
# takes seconds rather than the minutes the sanitized one would; LAYERED_SEEDS writes the ORA and PSD drawings.
# The synthetic session is small (96x80 frames, no co-articulation), so the actor trains in seconds.
set -eu
coart=$1 layered=$2 out=$3
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { "$coart" "$@" > /dev/null; }
for t in session-manifest template-json character-folder character-pack actor-pack curves-csv truth-csv \
         osc-mapping project-file layered-art layered-psd; do
  mkdir -p "$out/$t"
done

run template default --out "$out/template-json/default.json"
run osc-mapping --out "$out/osc-mapping/default.json"
cp "$src/characters/pip/manifest.json" "$out/character-folder/pip.json"

run synth session --identity 3 --seed 1 --markers --size 96x80 --out "$work/session"
cp "$work/session/manifest.json" "$out/session-manifest/synth-markers.json"
# A recorded session as a user builds one: two clips with a range and a bounded gesture, no ground truth.
run session new --actor me --out "$work/mine"
run session add "$work/mine" --gesture neutral --video "$work/session/neutral.mkv"
run session add "$work/mine" --gesture smile --video "$work/session/smile.mkv" --range 2:20 --bounded 4:12
cp "$work/mine/manifest.json" "$out/session-manifest/recorded.json"
run synth performance --identity 3 --seed 2 --seconds 1 --markers --size 96x80 --out "$work/perf"
cp "$work/perf/truth.csv" "$out/truth-csv/synth.csv"

run new "$work/trained.coart"
run train "$work/trained.coart" --actor ann --session "$work/session/manifest.json" --folds 0
run export "$work/trained.coart" --actor ann --out "$out/actor-pack/ann.zip"
run analyze "$work/trained.coart" "$work/perf/performance.mkv" --actor ann --out "$out/curves-csv/synth.csv"

# A project with one of everything but clips' media: an imported actor (models only), a character, a take.
run new "$out/project-file/empty.coart"
run new "$work/small.coart"
run import "$out/actor-pack/ann.zip" "$work/small.coart"
run character import "$work/small.coart" "$src/characters/pip"
run export "$work/small.coart" --character pip --out "$out/character-pack/pip.zip"
run analyze "$work/small.coart" "$work/perf/performance.mkv" --actor ann --take t1
run export "$work/small.coart" --copy "$out/project-file/small.coart"

"$layered" "$out/layered-art" "$out/layered-psd" > /dev/null
echo "$out: seeds for $(ls "$out" | wc -l) targets, $(find "$out" -type f | wc -l) files"
