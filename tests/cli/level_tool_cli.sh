#!/usr/bin/env bash
# tarn-level through the real binary: info's JSON, validate, set (saved, and every refusal
# leaving the level byte for byte as it was), export (the file loads back through
# `tarn-viewer --check-asset` with the triangle count the export printed) and the refusals.
# usage: level_tool_cli.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
tool=$bin/tarn-level
source "$(dirname "$0")/refusals.sh"
fingerprint() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }

# --- help ---
"$tool" --help >"$scratch/help" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] &&
  grep -q '^usage: tarn-level SUBCOMMAND' "$scratch/help" && grep -q '^  export ' "$scratch/help" &&
  ok "--help lists the subcommands" || bad "--help: $(cat "$scratch/help" "$scratch/err")"
"$tool" set --help >"$scratch/help" && grep -q '^  fog.density  *per m, \[0, 10\]$' "$scratch/help" &&
  grep -q -- '--surface ID' "$scratch/help" && ok "set --help lists the keys with units and ranges" ||
  bad "set --help: $(cat "$scratch/help")"

# --- info ---
"$tool" info "$src/levels/twin-lakes" >"$scratch/info.json" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] &&
  grep -q '"name": "Twin Lakes"' "$scratch/info.json" && ok "info runs" || bad "info: $(cat "$scratch/err")"
# One 2-space-indented object per surface: id, name, level_m, area_m2, cells.
tr -d ' \n' <"$scratch/info.json" >"$scratch/info.flat"
grep -Eq '"surfaces":\[\{"area_m2":[0-9.e+]+,"cells":[0-9]+,"id":1,"level_m":[-0-9.e]+,"name":"[^"]*"\}' "$scratch/info.flat" &&
  ok "info: surfaces with area_m2, cells, id, level_m, name" || bad "info surfaces: $(head -c 400 "$scratch/info.flat")"
grep -Eq '"props":\[\{"asset":"props/jetty.glb"' "$scratch/info.flat" && grep -Eq '"cameras":\[\{"end_s"' "$scratch/info.flat" &&
  ok "info: props and cameras" || bad "info props/cameras"
# The pool level's one surface: its cells counted from the mask, 0.5 m x 0.5 m each inside.
"$tool" info "$src/tests/golden/levels/pool" | tr -d ' \n' >"$scratch/pool.flat"
cells=$(grep -Eo '"cells":[0-9]+' "$scratch/pool.flat" | head -1 | cut -d: -f2)
area=$(grep -Eo '"area_m2":[0-9.e+]+' "$scratch/pool.flat" | head -1 | cut -d: -f2)
[[ -n $cells && $cells -gt 0 ]] && awk -v a="$area" -v c="$cells" 'BEGIN { exit !(a > 0 && a <= c * 0.25 + 1e-6) }' &&
  ok "info: pool has $cells cells, $area m²" || bad "info pool: cells '$cells' area '$area'"

# --- validate ---
"$tool" validate "$src/levels/terraces" >"$scratch/out" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] &&
  grep -q 'levels/terraces/level.json: valid$' "$scratch/out" && ok "validate: a good level" || bad "validate: $(cat "$scratch/out" "$scratch/err")"
cp -r "$src/levels/terraces" "$scratch/broken"
sed -i 's/"level_m": \([0-9.]*\)/"level_m": "high"/' "$scratch/broken/level.json"
refused "validate: a bad level" ".*/broken/level.json: water.surfaces\[0\].level_m: must be a number, is a string$" validate "$scratch/broken"
refused "validate: no level" ".*/nope/level.json: file: not found" validate "$scratch/nope"

# --- set ---
cp -r "$src/levels/twin-lakes" "$scratch/lake"
"$tool" set "$scratch/lake" --surface 2 fog.density=0.3 sim.wave_speed=7.5 name=Harbour fog.color=0.1,0.2,0.3 \
  >"$scratch/out" 2>"$scratch/err" && [[ ! -s "$scratch/err" ]] && ok "set runs" || bad "set: $(cat "$scratch/err")"
tr -d ' \n' <"$scratch/lake/level.json" >"$scratch/lake.flat"
grep -q '"id":2,"name":"Harbour","level_m":[-0-9.]*,"fog":{"color":\[0.1,0.2,0.3\],"density":0.3}' "$scratch/lake.flat" &&
  grep -q '"wave_speed":7.5' "$scratch/lake.flat" && ok "set: saved in level.json" || bad "set: not saved: $(head -c 600 "$scratch/lake.flat")"
"$tool" validate "$scratch/lake" >/dev/null && ok "set: the saved level loads" || bad "set: the saved level does not load"
[[ -f "$scratch/lake/level.json.bak" ]] && ok "set: the level before kept as .bak" || bad "set: no .bak"
before=$(fingerprint "$scratch/lake")
untouched() { [[ $(fingerprint "$scratch/lake") == "$before" ]] && ok "  ... level untouched" || bad "  ... level changed"; }
refused "set: unknown key" ".*/lake/level.json: water.surfaces\[1\].fog.densty: is not a surface setting \(see --help\)$" set "$scratch/lake" --surface 2 fog.densty=1; untouched
refused "set: out of range" ".*/lake/level.json: water.surfaces\[1\].fog.density: must be in \[0, 10\], is 20$" set "$scratch/lake" --surface 2 fog.density=0.5 fog.density=20; untouched
refused "set: not a number" ".*/lake/level.json: water.surfaces\[1\].sim.damping: must be a number, is nan$" set "$scratch/lake" --surface 2 sim.damping=nan; untouched
refused "set: bad model" ".*water.surfaces\[1\].sim.model: must be wave or columns, is waves$" set "$scratch/lake" --surface 2 sim.model=waves; untouched
# The whole level's rules, not only the key's range: Twin Lakes stretched to 5 km a side, where
# 0.3 m cells on the lower lake take the simulation over its cell budget.
cp -r "$src/levels/twin-lakes" "$scratch/wide"
sed -i '8,9s/512.0/5000.0/' "$scratch/wide/level.json"
wide_before=$(fingerprint "$scratch/wide")
refused "set: over the cell budget" ".*/wide/level.json: water.surfaces\[1\].sim.cell_m: the simulation grids need .* over the budget" set "$scratch/wide" --surface 2 sim.cell_m=0.3
[[ $(fingerprint "$scratch/wide") == "$wide_before" ]] && ok "  ... level untouched" || bad "  ... level changed"
refused "set: no such surface" ".*/lake/level.json: --surface: no surface with id 9 \(the level has: 1, 2, 3\)$" set "$scratch/lake" --surface 9 level_m=1; untouched
refused "set: no =" "level_m: needs KEY=VALUE \(see --help\)$" set "$scratch/lake" --surface 2 level_m; untouched
refused "set: no --surface" "--surface: missing: the id of the surface to change$" set "$scratch/lake" level_m=1; untouched
refused "set: nothing to set" "KEY=VALUE: missing: at least one setting" set "$scratch/lake" --surface 2; untouched
refused "set: bad id" "--surface: needs a surface id, in \[1, 65535\]$" set "$scratch/lake" --surface 0 level_m=1; untouched

# --- export ---
for level in levels/twin-lakes levels/terraces tests/golden/levels/pool; do
  name=$(basename "$level")
  if "$tool" export "$src/$level" "$scratch/$name.glb" >"$scratch/out" 2>"$scratch/err"; then
    exported=$(grep -Eo ': triangles [0-9]+' "$scratch/out" | grep -Eo '[0-9]+')
    loaded=$("$bin/tarn-viewer" --check-asset "$scratch/$name.glb" | grep -Eo 'triangles [0-9]+' | grep -Eo '[0-9]+')
    echo "     $name: export says $exported triangles, --check-asset loads $loaded ($(cat "$scratch/out"))"
    [[ -n $exported && $exported == "$loaded" ]] && ok "export $name: loads back with its $exported triangles" ||
      bad "export $name: exported '$exported', loaded '$loaded'"
  else
    bad "export $name: $(cat "$scratch/err")"
  fi
done
# A finer bound gives more terrain triangles; both .gltf forms load back.
coarse=$("$tool" export "$src/levels/terraces" "$scratch/c.glb" --terrain-error 1 | grep -Eo 'terrain [0-9]+' | grep -Eo '[0-9]+')
fine=$("$tool" export "$src/levels/terraces" "$scratch/f.glb" --terrain-error 0.01 | grep -Eo 'terrain [0-9]+' | grep -Eo '[0-9]+')
[[ -n $coarse && -n $fine && $fine -gt $coarse ]] && ok "--terrain-error: 0.01 m gives $fine terrain triangles, 1 m $coarse" ||
  bad "--terrain-error: fine '$fine' coarse '$coarse'"
"$tool" export "$src/levels/twin-lakes" "$scratch/embedded.gltf" >/dev/null &&
  "$bin/tarn-viewer" --check-asset "$scratch/embedded.gltf" >/dev/null && [[ ! -e "$scratch/embedded.bin" ]] &&
  ok "export .gltf with embedded buffers" || bad "export .gltf embedded"
"$tool" export "$src/levels/twin-lakes" "$scratch/apart.gltf" --buffers separate >/dev/null &&
  "$bin/tarn-viewer" --check-asset "$scratch/apart.gltf" >/dev/null && [[ -f "$scratch/apart.bin" ]] &&
  ok "export .gltf with a .bin beside it" || bad "export .gltf separate"
! ls -a "$scratch" | grep -q '\.tmp-' && ok "export: no temporary files left" || bad "export: temporary files left"
refused "export: bad extension" "OUT: must end in .glb or .gltf$" export "$src/levels/terraces" "$scratch/x.obj"
refused "export: --buffers with .glb" "--buffers: is for a .gltf" export "$src/levels/terraces" "$scratch/x.glb" --buffers separate
refused "export: bad --buffers" "--buffers: must be embedded or separate$" export "$src/levels/terraces" "$scratch/x.gltf" --buffers inline
refused "export: negative error" "--terrain-error: needs metres, in \[0, 1000\]$" export "$src/levels/terraces" "$scratch/x.glb" --terrain-error -1
refused "export: no folder" ".*/no/x.glb: folder: does not exist or is not a folder$" export "$src/levels/terraces" "$scratch/no/x.glb"
mkdir "$scratch/taken.glb"
refused "export: a folder in the way" ".*/taken.glb: is a folder, not a file: it is not replaced$" export "$src/levels/terraces" "$scratch/taken.glb"
ln -s "$scratch/elsewhere.glb" "$scratch/link.glb"
refused "export: a link in the way" ".*/link.glb: is a symbolic link, not a file: it is not replaced$" export "$src/levels/terraces" "$scratch/link.glb"
[[ -L "$scratch/link.glb" && ! -e "$scratch/elsewhere.glb" ]] && ok "  ... the link kept, nothing written through it" || bad "  ... the link replaced or followed"
refused "export: missing OUT" "OUT: missing" export "$src/levels/terraces"
refused "export: bad level" ".*/broken/level.json: water.surfaces\[0\].level_m" export "$scratch/broken" "$scratch/x.glb"
[[ ! -e "$scratch/x.glb" ]] && ok "refused exports wrote nothing" || bad "a refused export wrote x.glb"

# --- fill ---
# Terraces' first pond sits in a hollow whose brim is 52.02 m (the editor shows the same);
# the pond's own water is another surface's, so the plain fill refuses, and
# --into-other-surfaces takes it over.
cp -r "$src/levels/terraces" "$scratch/hollow"
hollow_before=$(fingerprint "$scratch/hollow")
hollow_untouched() { [[ $(fingerprint "$scratch/hollow") == "$hollow_before" ]] && ok "  ... level untouched" || bad "  ... level changed"; }
refused "fill: in another surface's water" ".*/hollow/level.json: --at: \(26.3, 16.3\) is in another surface's water \(--into-other-surfaces takes it over\)$" fill "$scratch/hollow" --at 26.3,16.3; hollow_untouched
refused "fill: no hollow" ".*/hollow/level.json: --at: \(169, 190.3\) is in no hollow: the water runs off the terrain's edge$" fill "$scratch/hollow" --at 169,190.3; hollow_untouched
refused "fill: off the terrain" ".*/hollow/level.json: --at: \(-5, 3\) is off the terrain$" fill "$scratch/hollow" --at -5,3; hollow_untouched
refused "fill: bad --at" "--at: needs X,Z: two finite numbers in metres$" fill "$scratch/hollow" --at 1,nan; hollow_untouched
refused "fill: no --at" "--at: missing: the terrain point X,Z to fill from$" fill "$scratch/hollow"; hollow_untouched
"$tool" fill "$scratch/hollow" --at 26.3,16.3 --into-other-surfaces --name "Brim pond" >"$scratch/out" 2>"$scratch/err" &&
  [[ ! -s "$scratch/err" ]] && ok "fill runs" || bad "fill: $(cat "$scratch/err")"
tr -d ' \n' <"$scratch/out" >"$scratch/fill.flat"
grep -Eq '^\{"cells":[0-9]+,"id":25,"level_m":52\.0[0-9]*,"spills_off_edge":false\}$' "$scratch/fill.flat" &&
  ok "fill: prints id, level_m at the brim, cells" || bad "fill output: $(cat "$scratch/fill.flat")"
"$tool" validate "$scratch/hollow" >/dev/null && "$tool" info "$scratch/hollow" | tr -d ' \n' |
  grep -Eq '"id":25,"level_m":52\.0[0-9]*,"name":"Brimpond"' && ok "fill: saved, the new surface in info" ||
  bad "fill: not saved: $("$tool" info "$scratch/hollow" | tr -d ' \n' | grep -o '"id":25[^}]*')"

# --- the subcommand table ---
refused "no subcommand" "SUBCOMMAND: missing: name a subcommand \(see --help\)$"
refused "unknown subcommand" "flood: unknown subcommand \(see --help\)$" flood "$src/levels/terraces" --at 1,2
refused "unknown option" "--warp: unknown option \(see --help\)$" info "$src/levels/terraces" --warp
refused "two levels" "" info "$src/levels/terraces" "$src/levels/twin-lakes"

finish
