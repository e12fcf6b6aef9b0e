#!/usr/bin/env bash
# The refactoring check of brdf-render: renders a fixed matrix (every mode and
# variant, three BRDFs, a shipped map and a Blender HDRI, the sphere and an OBJ
# mesh, fixed seeds, small images) with the tools of one bin folder, and
# compares two such sets bit for bit: every EXR's pixels and metadata (timings
# excepted), the PNGs byte for byte.
#
#   tests/matrix/render_matrix.sh render BIN_DIR DATA_DIR OUT_DIR
#   tests/matrix/render_matrix.sh compare REFERENCE_DIR OUT_DIR
#
# PNGs need the OpenImageIO plug-in: BIN_DIR/../lib/brdf-ibl, or $BRDFIBL_PLUGIN_DIR
# (e.g. build/lib/brdf-ibl for a bin folder without one).
#
# A refactor renders once with the old tools (the reference set, kept outside
# git), once with the new, and compares: exit 0 when every file agrees, 1 with
# one line per difference. A few minutes on llvmpipe.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
blender=/usr/share/blender/datafiles/studiolights/world

render() {
  local bin=$(cd "$1" && pwd) data=$(cd "$2" && pwd) out=$3
  mkdir -p "$out"
  out=$(cd "$out" && pwd)
  export BRDFIBL_DATA_DIR=$data
  # Inputs under one relative folder, so the metadata's paths agree between sets.
  rm -rf "$out/in" "$out/img"
  mkdir -p "$out/in" "$out/img"
  cp "$data/brdfs/lambert.brdf" "$data/brdfs/ggx.brdf" "$data/brdfs/ward.brdf" "$data/envmaps/sky-sun.exr" \
    "$here/torus.obj" "$out/in/"
  cd "$out"
  # The Blender map as a small cube file (the cube-file path; keeps the convolution short).
  "$bin/latlong2cube" "$blender/city.exr" -o in/city.cube.exr --face-size 24 --sanitize >/dev/null
  local brdfs=(in/lambert.brdf in/ggx.brdf in/ward.brdf)
  local -a variants=(
    "uniform|--mode uniform --samples 8 --passes 2"
    "env-is|--mode env-is --samples 8 --passes 2"
    "brdf-is|--mode brdf-is --samples 8 --passes 2"
    "mis|--mode mis --samples 8 --passes 2"
    "mis-power|--mode mis --mis-heuristic power --mis-env-fraction 0.25 --samples 8"
    "mis-one|--mode mis --mis-sampling one-sample --samples 8 --passes 2"
    "mis-auto|--mode mis --mis-env-fraction auto --samples 8"
    "conv|--mode convolution --level 1"
    "conv-k2|--mode convolution --level 2 --convolution-definition 2 --passes 3 --convolution-order linear"
    "conv-bound|--mode convolution --level 2 --convolution-definition 3 --convolution-draw-plan bound"
    "conv-auto|--mode convolution --level auto"
    "directional|--mode directional --light-dir 1,2,3 --passes 2"
  )
  local maps=(in/sky-sun.exr in/city.cube.exr)
  local meshes=(sphere in/torus.obj)
  local n=0
  for v in "${variants[@]}"; do
    local name=${v%%|*} args=${v#*|}
    for m in 0 1; do
      [[ $name == directional && $m == 1 ]] && continue  # no environment
      for o in 0 1; do
        local tag=$name-map$m-obj$o extra=()
        # A rotated environment and a perspective camera on some of them.
        ((o == 1)) && extra+=(--theta 20 --phi 75)
        [[ $name == mis || $name == conv-auto || $name == uniform ]] && ((m == 1)) && extra+=(--camera persp --fov 40)
        # shellcheck disable=SC2086
        "$bin/brdf-render" "${brdfs[@]}" $args --ibl "${maps[$m]}" --mesh "${meshes[$o]}" --resolution 20x16 \
          --seed 7 --variance --quiet "${extra[@]}" --export "img/$tag" --stats "img/$tag.json"
        n=$((n + 1))
      done
    done
  done
  echo "render_matrix: $n runs of ${#brdfs[@]} BRDFs into $out/img"
}

case "${1:-}" in
  render)
    [[ $# == 4 ]] || { echo "usage: $0 render BIN_DIR DATA_DIR OUT_DIR" >&2; exit 64; }
    render "$2" "$3" "$4"
    ;;
  compare)
    [[ $# == 3 ]] || { echo "usage: $0 compare REFERENCE_DIR OUT_DIR" >&2; exit 64; }
    /usr/bin/python3 "$here/compare_renders.py" "$2/img" "$3/img"
    ;;
  *)
    echo "usage: $0 render BIN_DIR DATA_DIR OUT_DIR | compare REFERENCE_DIR OUT_DIR" >&2
    exit 64
    ;;
esac
