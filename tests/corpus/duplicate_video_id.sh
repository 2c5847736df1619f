#!/usr/bin/env bash
# Two annotation files of one video (the same video.id) are an error of `make`, naming both
# files and the id, before anything is merged; a second `make` says it again; once one of
# them is given its own id, make goes through.
#   duplicate_video_id.sh FOON_ANNOTATE FOON_MERGE FOON_RETRIEVE
set -u
annotate=$(realpath "$1") merge=$(realpath "$2") retrieve=$(realpath "$3")
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
corpus=$work/corpus build=$work/build
cp -r "$root/videos_annotations" "$corpus"
# The same video annotated twice, under another file name (its id unchanged).
cp "$corpus/crushed-ice.yaml" "$corpus/ice-crushed.yaml"

run() {
  make -C "$root" BUILD="$build" CORPUS="$corpus" LABELS="$corpus/labels.yaml" \
    ANNOTATE="$annotate" MERGE="$merge" RETRIEVE="$retrieve" pipeline >"$work/make.txt" 2>&1
}

expected="$corpus/crushed-ice.yaml and $corpus/ice-crushed.yaml annotate one video, 'crushed-ice' (their video.id): keep one, or give each its own id"
for attempt in first second; do
  run
  status=$?
  if [ $status != 2 ]; then
    echo "$attempt make: exited $status with two annotations of crushed-ice, not 2"
    failed=1
  elif ! grep -qxF "check-video-ids: error: $expected" "$work/make.txt"; then
    echo "$attempt make: exited $status, not saying: check-video-ids: error: $expected"
    cat "$work/make.txt"
    failed=1
  elif [ -e "$build/universal.txt" ] || [ -n "$(ls "$build"/batches/*.foonpack 2>/dev/null)" ]; then
    echo "$attempt make: merged before saying the video id is annotated twice"
    failed=1
  else
    echo "$attempt make: exited $status: $expected"
  fi
done

sed -i 's/^  id: crushed-ice$/  id: ice-crushed/' "$corpus/ice-crushed.yaml"
if run && grep -q '"ice-crushed"' "$build/universal.json" && grep -q '"crushed-ice"' "$build/universal.json"; then
  echo "with its own id, the second annotation is merged beside the first"
else
  echo "with its own id, the second annotation was not merged (make exited $?)"
  cat "$work/make.txt"
  failed=1
fi
exit $failed
