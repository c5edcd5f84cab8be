#!/usr/bin/env bash
# Installs the Debian packages FACT Studio needs (those missing), builds it, and runs the
# main jobs: the FACT analysis of the paper's three-legged TCA robot (Fig. 10), and the
# figures of every scene under scenes/ (PNG files in figures/, with the gallery
# figures/index.html).
set -euo pipefail
cd "$(dirname "$0")"
source tools/deps.sh
fact_install_missing
fact_build build
./build/app/factstudio analyze scenes/fig10-tca-robot.yaml
./build/app/factstudio figures -o figures
