#!/usr/bin/env bash
# Regenerates coils/*.json, the coils of [Matthaeus2008] (L. Matthaeus, "A robotic assistance system
# for transcranial magnetic stimulation and its application to motor cortex mapping", Luebeck
# 2008, section 4.4.2), with the CLI's parametric generators. The outputs are committed; rerun
# after changing a generator and review the diff.
#   usage: scripts/generate-coils.sh [path/to/corticomap]   (default build/bin/corticomap)
set -euo pipefail
cd "$(dirname "$0")/.."
CLI=${1:-build/bin/corticomap}
THESIS="Matthaeus 2008 thesis (robotic TMS, Luebeck)"

"$CLI" coil generate --kind concentric --layers 3 --turns 7 --inner-radius 5 --outer-radius 32.5 \
  --layer-spacing 6 --name "Medtronic MCF-75 (circular)" \
  --source "$THESIS, section 4.4.2.1: 3 layers x 7 concentric circles, equally spaced radii 5 to 32.5 mm, layers at z = 0, -6, -12 mm. The data sheet's 'inner diameter 5 mm, outer diameter 32.5 mm' is read as radii: only then does E at z = 5 mm peak at x = 24 mm as measured (radii: 23.7 mm; diameters: 12.6 mm), and a 75 mm coil has windings about 65 mm across." \
  --out coils/MCF-75.json

"$CLI" coil generate --kind figure8 --turns 10 --inner-radius 17.5 --outer-radius 37.5 --separation 65 \
  --name "Medtronic MCF-B65 (figure-of-eight)" \
  --source "$THESIS, section 4.4.2.2: 2 x 10 concentric circles, radii 17.5 to 37.5 mm, wing centres 65 mm apart, planar (z = 0)." \
  --out coils/MCF-B65.json

"$CLI" coil generate --kind figure8 --turns 9 --inner-radius 26 --outer-radius 44 --separation 90 \
  --name "MagStim 70 mm figure-of-eight" \
  --source "$THESIS, section 4.4.2.2: 2 x 9 concentric circles, radii 26 to 44 mm, wing centres 90 mm apart, planar (z = 0)." \
  --out coils/MagStim-70.json

"$CLI" coil generate --kind angled-figure8 --turns 10 --inner-radius 5 --outer-radius 25 --separation 50 \
  --inclination 14.5 --points-per-turn 128 --name "Medtronic MC-B70 (angled figure-of-eight)" \
  --source "$THESIS, section 4.4.2.3 and Fig. 4.6A: 10 concentric windings per wing, inner diameter 10 mm, outer diameter 50 mm (radii 5 to 25 mm), wing centres 50 mm apart, the wing parts beyond the wing centres inclined by 14.5 degrees (idealised data from the Medtronic data sheet). Windings as 128-point polygons." \
  --out coils/MC-B70.json

for f in coils/MCF-75.json coils/MCF-B65.json coils/MagStim-70.json coils/MC-B70.json; do
  "$CLI" coil info "$f" | head -4
done
