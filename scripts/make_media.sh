#!/usr/bin/env bash
# Makes the README's pictures of pedestrian_may_cross with the project's own tools (the twin's
# off-screen clips, then ffmpeg to place frames side by side and to make a GIF):
#   media/pedestrian_may_cross_compare.png  multi | most_likely | conservative at sim time T
#   media/pedestrian_may_cross_multi.gif    multi for 4 s from G, 320 px wide, 10 fps
# Usage: scripts/make_media.sh [BUILD_DIR] [T] [G]   (defaults: build, 4.5: before the reveal at
# about 5.3 s, while multi keeps a trunk and one branch per future and has slowed; most_likely
# has not; G 4: the reveal and multi's stop)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
t=${2:-4.5}
gif_start=${3:-4}
scenario=models/scenarios/pedestrian_may_cross.yaml
fps=10
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for planner in multi most_likely conservative; do
  "$build/bin/twin" run "$scenario" --planner "$planner" --frames "$work/$planner" \
    --fps "$fps" --size 640x480 >/dev/null
done

# frame k shows sim time k / fps
k=$(printf '%06d' "$(awk -v t="$t" -v f="$fps" 'BEGIN { printf "%d", t * f + 0.5 }')")
mkdir -p media
ffmpeg -v error -y -i "$work/multi/frame_$k.png" -i "$work/most_likely/frame_$k.png" \
  -i "$work/conservative/frame_$k.png" \
  -filter_complex "[0][1][2]hstack=inputs=3,scale=1440:-2:flags=lanczos" \
  media/pedestrian_may_cross_compare.png
ffmpeg -v error -y -framerate "$fps" \
  -start_number "$(awk -v t="$gif_start" -v f="$fps" 'BEGIN { printf "%d", t * f + 0.5 }')" -i "$work/multi/frame_%06d.png" \
  -frames:v 40 \
  -vf "scale=320:-2:flags=lanczos,split[a][b];[a]palettegen=max_colors=64[p];[b][p]paletteuse=dither=bayer" \
  media/pedestrian_may_cross_multi.gif
ls -l media/pedestrian_may_cross_compare.png media/pedestrian_may_cross_multi.gif
