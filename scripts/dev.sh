#!/usr/bin/env bash
# One-stop set-up for a fresh Debian 12 machine (idempotent), then a job:
#   bash scripts/dev.sh example   solve the bundled example mission
#   bash scripts/dev.sh test      run the C++ tests (ctest) and the Python tests (pytest)
#   bash scripts/dev.sh lint      ruff check, ruff format --check, clang-format, mypy
#   bash scripts/dev.sh setup     only install and build
# Installs the Debian packages that are missing (apt-get; needs root or sudo),
# creates .venv, installs the Python tools, builds and installs missionplan.
set -euo pipefail
cd "$(dirname "$0")/.."
job="${1:-example}"

APT_PACKAGES=(
  build-essential pkg-config
  libompl-dev libfcl-dev libeigen3-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev clang-format
  chromium chromium-driver fonts-liberation
)
# chromium, chromium-driver (and a font for it): the web page's end-to-end tests (Selenium
# drives Debian's headless Chromium through /usr/bin/chromedriver). The page's
# Leaflet and CodeMirror are vendored (scripts/vendor_web.sh refreshes them
# from libjs-leaflet and libjs-codemirror), so those are not needed here.
PY_PACKAGES=(scikit-build-core pybind11 numpy pytest hypothesis cmake ninja pillow pyyaml matplotlib jsonschema rosbags mypy ruff
             starlette uvicorn httpx2 selenium)

log() { printf '== %s\n' "$*" >&2; }

install_debian_packages() {
  local missing=()
  for p in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ! python3 -c "import venv, ensurepip" 2>/dev/null; then missing+=(python3-venv python3-dev); fi
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  log "installing Debian packages: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

setup_python() {
  if [ ! -x .venv/bin/python ]; then
    log "creating .venv"
    python3 -m venv .venv
  fi
  log "installing Python build and test tools"
  .venv/bin/python -m pip install -q --disable-pip-version-check "${PY_PACKAGES[@]}"
  log "building and installing missionplan (C++ core, Python package, missionplan-cli)"
  CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}" \
    .venv/bin/python -m pip install -q --disable-pip-version-check --no-build-isolation -Cbuild-dir=build/wheel .
}

run_ctest() {
  log "building and running the C++ tests"
  local cm=.venv/bin/cmake
  "$cm" -S . -B build/ctest -G Ninja -DCMAKE_BUILD_TYPE=Release -DMISSIONPLAN_BUILD_PYTHON=OFF \
    -DMISSIONPLAN_WERROR="${MISSIONPLAN_WERROR:-OFF}" -DCMAKE_MAKE_PROGRAM="$PWD/.venv/bin/ninja" >/dev/null
  "$cm" --build build/ctest -j "$(nproc)"
  .venv/bin/ctest --test-dir build/ctest --output-on-failure -j "$(nproc)"
}

run_lint() {
  log "checking style: ruff check and ruff format --check (rules in pyproject.toml)"
  .venv/bin/ruff check python tests benchmarks
  .venv/bin/ruff format --check python tests benchmarks
  log "checking C++ style: clang-format (.clang-format)"
  git ls-files 'cpp/*.cpp' 'cpp/*.h' 'tests/cpp/*.cpp' 'tests/cpp/*.h' 'benchmarks/cpp/*.cpp' \
    'benchmarks/cpp/*.h' | xargs clang-format --dry-run -Werror
  log "checking types: mypy (settings in pyproject.toml)"
  .venv/bin/python -m mypy
}

run_pytest() {
  log "running the Python tests"
  PATH="$PWD/.venv/bin:$PATH" .venv/bin/python -m pytest -q tests/python
}

case "$job" in
  setup|example|test) install_debian_packages; setup_python ;;
  lint)
    # Only the linter: it does not need the build (nor reinstall the package).
    command -v clang-format >/dev/null || install_debian_packages
    [ -x .venv/bin/python ] || python3 -m venv .venv
    [ -x .venv/bin/ruff ] && [ -x .venv/bin/mypy ] ||
      .venv/bin/python -m pip install -q --disable-pip-version-check ruff mypy numpy ;;
  *) echo "usage: $0 example|test|lint|setup" >&2; exit 2 ;;
esac
case "$job" in
  setup) ;;
  example) .venv/bin/missionplan solve examples/office_mission7.json --seed 1 ;;
  test) run_ctest; run_pytest ;;
  lint) run_lint ;;
esac
