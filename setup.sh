#!/usr/bin/env bash
# Installs the Debian packages FACT Studio needs (those missing), builds it, installs it
# into ~/.local (the program, its man page and completions, the examples), and runs the
# main jobs: the FACT analysis of the paper's three-legged TCA robot (Fig. 10), and the
# figures of every scene under scenes/ (PNG files in figures/, with the gallery
# figures/index.html).
set -euo pipefail
cd "$(dirname "$0")"
source tools/deps.sh
fact_install_missing
fact_build build
cmake --install build --prefix "$HOME/.local" >/dev/null
# import factstudio in a new shell: the user site of Debian's python3 names the package's folder.
if [ -d "$HOME/.local/lib/python3/dist-packages/factstudio" ]; then
  site=$(/usr/bin/python3 -m site --user-site)
  mkdir -p "$site"
  echo "$HOME/.local/lib/python3/dist-packages" > "$site/factstudio.pth"
  echo "installed the Python package factstudio in $HOME/.local/lib/python3/dist-packages (on python3's path through $site/factstudio.pth)" >&2
fi
echo "installed factstudio in $HOME/.local/bin (man factstudio; examples in $HOME/.local/share/factstudio/examples)" >&2
case ":$PATH:" in
  *":$HOME/.local/bin:"*) ;;
  *) echo "add it to PATH: export PATH=\"\$HOME/.local/bin:\$PATH\"" >&2 ;;
esac
"$HOME/.local/bin/factstudio" analyze scenes/fig10-tca-robot.yaml
"$HOME/.local/bin/factstudio" figures -o figures
