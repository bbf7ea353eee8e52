#!/usr/bin/env bash
# The main job: installs what is missing, builds the offroad command and runs it. For now it
# computes the characteristic table of the seed's Table 4.1 tyre on its sandy loam with the
# extended model (chapter 4) and draws its plots, into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target offroad
mkdir -p out
build/bin/offroad tyre --model extended --tyre 7.50x18-table-4.1 --soil sandy-loam-table-4.1 \
  --load 5.2kN --slip=-0.9:0.9:0.05 --alpha 0:45:1deg \
  --out out/table-4.1-extended.csv --plot out/table-4.1-extended.png
echo "wrote out/table-4.1-extended.csv and out/table-4.1-extended.png"
