# Sourced by main.sh and test.sh: installs what the build and the tests need
# on a fresh Debian machine (Rust and Python 3.11 present, run as root), and
# does nothing that is already done, so both commands can be rerun freely.

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
PY_PACKAGES=(fmpy numpy matplotlib pytest "dask[distributed]" pandas tqdm)
export DEBIAN_FRONTEND=noninteractive

log() { echo "[setup] $*"; }

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
        echo "[setup] need root for: $*" >&2; return 1; fi
}

APT_UPDATED=0
apt_install() {
    if [ "$APT_UPDATED" = 0 ]; then
        log "apt-get update"
        as_root apt-get update -qq
        APT_UPDATED=1
    fi
    log "apt-get install $*"
    as_root apt-get install -y -qq --no-install-recommends "$@"
}

# Installs those of the packages "$@" that are not installed yet; says which
# could not be, and returns non-zero, if apt fails.
ensure_packages() {
    local missing=() p
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ "${#missing[@]}" = 0 ] && return 0
    apt_install "${missing[@]}" || {
        echo "[setup] could not install ${missing[*]}" >&2
        return 1
    }
}

# fmi-sys runs bindgen, which needs libclang.
ensure_libclang() {
    ensure_packages libclang-dev
}

# The win64 binaries (fmu-build --platforms win64) and their test under Wine:
# Debian's rustc-web/cargo-web with the exactly matching standard-library
# source (rust-web-src) build std for x86_64-pc-windows-gnu with -Zbuild-std
# (rustup's toolchain has no rust-src and can fetch no other target), mingw-w64
# links, Wine runs the C test driver. The packages install /usr/bin/cargo and
# /usr/bin/rustc beside rustup's, which stays the default on PATH: fmu-build
# calls the Debian pair by full path. Returns non-zero if apt cannot install them.
WINDOWS_TOOLCHAIN_PACKAGES=(rustc-web cargo-web rust-web-src libstd-rust-web-dev
    gcc-mingw-w64-x86-64 wine wine64)
ensure_windows_toolchain() {
    ensure_packages "${WINDOWS_TOOLCHAIN_PACKAGES[@]}" || {
        echo "[setup] FMUs get binaries/linux64 only" >&2
        return 1
    }
    # The std build for the target takes minutes: keep the cross build's
    # target directory outside the clone, so fresh clones reuse it (fmu-build
    # locks it and rebuilds only the workspace crates after another clone's build).
    export R2R_CROSS_TARGET_DIR="${R2R_CROSS_TARGET_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/r2r-web/cross-target}"
}

# The FMI 3.0 FMUs' third platform, aarch64-linux (docs/platforms.md): the
# same rustc-web and std source as win64's, Debian's aarch64 gcc (linker and
# the sysroot bindgen reads), and qemu-user to run the C driver on the
# binary (tests/fmi3_platforms.rs). Returns non-zero if apt cannot install them.
AARCH64_TOOLCHAIN_PACKAGES=(crossbuild-essential-arm64 qemu-user)
ensure_aarch64_toolchain() {
    ensure_windows_toolchain || return 1
    ensure_packages "${AARCH64_TOOLCHAIN_PACKAGES[@]}" || {
        echo "[setup] FMI 3.0 FMUs get no aarch64-linux binary" >&2
        return 1
    }
}

ensure_cargo() {
    if ! command -v cargo >/dev/null; then
        [ -f "$HOME/.cargo/env" ] && . "$HOME/.cargo/env"
    fi
    command -v cargo >/dev/null || { echo "[setup] cargo not found: install Rust first" >&2; return 1; }
}

ensure_venv() {
    if [ ! -x "$VENV/bin/python" ] || ! "$VENV/bin/python" -c "import sys" 2>/dev/null; then
        rm -rf "$VENV"
        log "python3 -m venv .venv"
        if ! python3 -m venv "$VENV" 2>/dev/null; then
            # Debian's python3 ships venv/ensurepip separately.
            rm -rf "$VENV"
            apt_install python3-venv
            python3 -m venv "$VENV"
        fi
    fi
    if ! "$VENV/bin/python" -c "import fmpy, numpy, matplotlib, pytest, distributed, pandas, tqdm" 2>/dev/null; then
        log "pip install ${PY_PACKAGES[*]}"
        "$VENV/bin/python" -m pip install -q --disable-pip-version-check "${PY_PACKAGES[@]}"
    fi
}

# What cargo needs (the build and the Rust tests but for the fmpy comparison).
setup_build() {
    ensure_cargo
    ensure_libclang
    # Matplotlib needs no display; keep its cache inside the repo's target/.
    export MPLBACKEND=Agg
    export MPLCONFIGDIR="$ROOT/target/mplconfig"
    mkdir -p "$MPLCONFIGDIR"
}

setup_all() {
    setup_build && ensure_venv
}
