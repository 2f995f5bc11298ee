#!/usr/bin/env bash
# The labelled sheets of docs/decode.md: the six expressions (FAP 2 at intensity 63) in a 3 x 2
# grid and the fourteen visemes (FAP 1, blend 63) in a 7 x 2 grid, front and three-quarter, on
# the heads given (default: builtin:10000 and quad). Each face is one frame of a .fap written
# here, decoded by `fae decode` and labelled and joined by ffmpeg (drawtext needs a font:
# DejaVu Sans, Debian's fonts-dejavu-core). Each picture is cropped to the face (the middle 56%
# across, 60% down from 14% below the top) with its label under it; each sheet is reduced to 192
# colours (an ffmpeg palette, no dithering).
# Usage: tools/expression_sheets.sh FAE_EXE OUT_DIR [HEAD...]
set -euo pipefail
fae=$1 out=$2
shift 2
heads=("$@")
((${#heads[@]})) || heads=(builtin:10000 quad)
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
[[ -f $font ]] || { echo "no $font (apt-get install fonts-dejavu-core)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
zeros() { printf '0 %.0s' $(seq 1 "$1"); }
expressions=(joy sadness anger fear disgust surprise)
visemes=(PP FF TH DD kk CH SS nn RR aa E ih oh ou)

# One .fap per sheet: frame k holds the k-th face (only FAP 1 or FAP 2 masked in).
{
  echo "2.1 expressions 25 6"
  for e in 1 2 3 4 5 6; do
    echo "0 1 $(zeros 66)"
    echo "$((e - 1)) $e 63 0 0 0 0"
  done
} > "$tmp/expressions.fap"
{
  echo "2.1 visemes 25 14"
  for v in $(seq 1 14); do
    echo "1 0 $(zeros 66)"
    echo "$((v - 1)) $v 0 63 0"
  done
} > "$tmp/visemes.fap"

sheet() {  # sheet NAME COLUMNS LABELS... : frames of $tmp/d/frames joined, labelled
  local name=$1 columns=$2
  shift 2
  local labels=("$@") n=${#labels[@]} inputs=() filter="" layout=""
  for ((k = 0; k < n; ++k)); do
    inputs+=(-i "$tmp/d/frames/frame_$(printf %06d $k).png")
    filter+="[$k:v]crop=w=iw*0.56:h=ih*0.6:x=iw*0.22:y=ih*0.14,scale=300:320,pad=300:352:0:0:0x202329,"
    filter+="drawtext=fontfile=$font:text='${labels[k]}':x=(w-text_w)/2:y=324:fontsize=22:fontcolor=white[l$k];"
    layout+="$((k % columns * 300))_$((k / columns * 352))|"
  done
  for ((k = 0; k < n; ++k)); do filter+="[l$k]"; done
  filter+="xstack=inputs=$n:layout=${layout%|},split[s1][s2];[s1]palettegen=max_colors=192[p];[s2][p]paletteuse=dither=none"
  ffmpeg -loglevel error -y "${inputs[@]}" -filter_complex "$filter" -frames:v 1 "$out/$name.png"
}

for head in "${heads[@]}"; do
  tag=${head//:/_}
  for view in front three_quarter; do
    for kind in expressions visemes; do
      rm -rf "$tmp/d"
      "$fae" --quiet decode --model "$head" --fap "$tmp/$kind.fap" --fit none --gltf none --no-mp4 --no-sheet \
        --width 540 --height 540 --view "$view" -o "$tmp/d"
      if [[ $kind == expressions ]]; then
        sheet "expressions_${tag}_$view" 3 "${expressions[@]}"
      else
        sheet "visemes_${tag}_$view" 7 "${visemes[@]}"
      fi
      echo "wrote $out/${kind}_${tag}_$view.png"
    done
  done
done
