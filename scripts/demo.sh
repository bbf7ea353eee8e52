#!/usr/bin/env bash
# The main job: installs what is missing, builds the offroad command and runs the ISO 3888-1 double lane
# change on a concrete road with its video: out/lane_change/ (time series, summary, plots) and
# out/lane_change.mp4.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target offroad
mkdir -p out
build/bin/offroad run scenarios/lane_change.yaml --out out/lane_change --video out/lane_change.mp4
