# Debian packages FACT Studio builds with, and a function that installs the missing ones.
# Sourced by setup.sh, test.sh and .ci/run.

FACT_PACKAGES=(
  cmake g++ make pkg-config ccache
  libeigen3-dev          # fact: linear algebra
  libyaml-cpp-dev        # app: scene files
  libcli11-dev           # app: command line
  nlohmann-json3-dev     # app: JSON reports
  libfmt-dev             # app: text reports
  catch2                 # tests (Catch2 v2)
  libbenchmark-dev       # bench/
  libassimp-dev          # geometry: mesh import
  libcgal-dev libgmp-dev libmpfr-dev   # geometry: TCA solids (corefinement)
  libembree-dev          # render: ray tracing (Embree 3)
  libosmesa6-dev         # render: off-screen OpenGL rasterizer
  libpng-dev             # render: PNG files
  libjpeg-dev            # render: JPEG files
  librsvg2-bin           # render: PDF figures (SVG to PDF with the font embedded)
  libfreetype-dev fonts-dejavu-core    # render: labels and legends
  ffmpeg                 # render: turntable and animation videos
  chromium               # tests: the HTML gallery and watch page in a real browser
  nodejs                 # web/: the 3D viewer's bundle (three.js, esbuild) and its tests
  emscripten node-acorn  # app/web/: the 3D views' live solver in WebAssembly (acorn: emcc's optimizer)
  pybind11-dev python3-dev python3-numpy   # python/: the factstudio package
  python3-pytest python3-pil               # tests/python/: the package against the command line
  jupyter-nbconvert python3-ipykernel python3-matplotlib python3-pandas   # examples/: the notebook, run by the tests
  python3 man-db         # tests: the documented examples, the installed man page
  python3-jsonschema     # tests: the JSON reports against docs/schema/
  poppler-utils          # tests: the text of PDF figures
  dpkg-dev lintian       # the Debian package (CPack) and its check
  slurm-wlm munge parallel   # tools/slurm/: the job array on a one-node test cluster, the GNU parallel recipe
)

# Only tools/fuzz.sh needs these: clang with libFuzzer and the sanitizer runtimes.
FACT_FUZZ_PACKAGES=(clang libclang-rt-14-dev)

# Installs the missing packages of FACT_PACKAGES, and of any other lists named as arguments.
fact_install_missing() {
  local missing=()
  local wanted=("${FACT_PACKAGES[@]}")
  for list in "$@"; do
    local -n extra="$list"
    wanted+=("${extra[@]}")
  done
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    fact_install_web
    return 0
  fi
  echo "Installing missing packages: ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
  fact_install_web
}

# The npm packages of web/ (package-lock.json), when they are missing or older than the lock.
fact_install_web() {
  if ! command -v npm >/dev/null; then
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends npm >&2
  fi
  if [ ! -f web/node_modules/.package-lock.json ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
    echo "Installing the npm packages of web/ (package-lock.json)" >&2
    npm ci --prefix web --no-audit --no-fund --loglevel=error >&2
  fi
}

fact_build() {
  local dir="${1:-build}"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$dir" -j"$(nproc)"
}
