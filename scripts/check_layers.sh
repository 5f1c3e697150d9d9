#!/usr/bin/env bash
# The layers as the compiler keeps them (docs/architecture.md): the core, the
# interface, fmu-build and the Python wheel (r2r-python) build without FMI
# bindings (no fmi-sys, no bindgen, so no libclang), and the core forbids
# unsafe code. Fails naming the crate.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
status=0
for crate in r2r-core r2r-interface fmu-build r2r-python; do
    # Normal and build dependencies: what building the crate needs.
    if cargo tree -q -p "$crate" -e normal,build --prefix none | grep -E '^(fmi-sys|bindgen|clang-sys) ' >/dev/null; then
        echo "layers: $crate depends on FMI bindings:"
        cargo tree -q -p "$crate" -e normal,build -i fmi-sys 2>/dev/null | head -20
        status=1
    else
        echo "layers: $crate builds without fmi-sys, bindgen and libclang"
    fi
done
if ! grep -q '^#!\[forbid(unsafe_code)\]' crates/core/src/lib.rs; then
    echo "layers: crates/core/src/lib.rs must forbid unsafe code"; status=1
fi
# No crate but the FMI face may reach up to it.
for crate in r2r-core r2r-interface; do
    if cargo tree -q -p "$crate" -e normal --prefix none | grep -E '^r2r-fmi2 ' >/dev/null; then
        echo "layers: $crate depends on r2r-fmi2"; status=1
    fi
done
# The tests check what the examples do, but import it from where the
# examples do (coupling/, bench/), never from examples/ itself.
if grep -rnE '/ *"examples"|examples/[a-z_]+\.py.*(import|spec_from)|#\[path = "[^"]*examples/' tests/; then
    echo "layers: tests/ must not import from examples/ (shared code goes to coupling/ or bench/)"; status=1
fi
# The three build on their own, without the FMI faces (the release build
# the main job's fmu-build is; their tests compile in the workspace's test
# build).
cargo build --release -q -p r2r-core -p r2r-interface -p fmu-build || status=1
exit "$status"
