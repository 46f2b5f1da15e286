#!/usr/bin/env bash
# Runs one libFuzzer target of build/fuzz with a seed corpus: the minimised corpus kept in
# tests/fuzz/corpus/NAME (what earlier long runs grew, merged with -merge=1) and the assets.
#   tests/fuzz/run.sh gltf|scene_file [libFuzzer flags...]
# The corpus grows in build/fuzz/corpus/NAME (seeds copied there first, the repository untouched);
# crashes land in build/fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/../.."
name=$1
shift
assets=${TWINLIGHT_ASSETS:-$PWD/tests/assets}
corpus=build/fuzz/corpus/$name
mkdir -p "$corpus" build/fuzz/artifacts
if [ -d "tests/fuzz/corpus/$name" ]; then
  cp -n tests/fuzz/corpus/"$name"/* "$corpus/" 2>/dev/null || true
fi
if [ "$name" = gltf ]; then
  # Every model and malformed file under 1 MiB (the large scans only slow each execution).
  find "$assets/models" "$assets/malformed" -type f \( -name '*.gltf' -o -name '*.glb' \) -size -1024k \
    -exec cp -n {} "$corpus/" \;
else
  find tests/scenes -name '*.json' -exec cp -n {} "$corpus/" \;
  printf '%s' '{"gltf": "builtin:default", "volumes": [{"shape": "box", "center": [2, 1, 0], "size": [4, 2, 4], "rotation_deg": [0, 30, 0], "falloff_start": 0.5, "scale_bias": 1.05}], "drop_shadow": {"node": "Hero", "width": 0.8, "height": 2.0}, "shadow_cookie": ["Wall_North"], "settings": {"ssao": {"radius": 0.5}, "shadows": {"cascades": 3, "resolution": 512}, "exposure": 1}}' \
    > "$corpus/design_example.json"
  printf '%s' '{"gltf": "builtin:town?blocks=2&seed=3", "camera": {"position": [1, 2, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y_deg": 50, "near": 0.1, "far": 90}, "sun": {"from": [0.4, 0.8, 0.3], "color": [1, 0.9, 0.8], "intensity": 2}, "rigs": {"light": {"axes": {"+y": [0.5, 0.5, 0.6], "-y": [-0.1, -0.1, -0.1]}, "lights": [{"from": [0, 1, 0], "intensity": 0.2}]}, "dark": {"sh9_radiance": [[1,1,1],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0],[0,0,0]]}}}' \
    > "$corpus/rigs.json"
fi
exec "build/fuzz/tests/fuzz/${name}_fuzz" -artifact_prefix=build/fuzz/artifacts/ -timeout=10 \
  -rss_limit_mb=2048 "$@" "$corpus"
