#!/bin/sh
# Builds Modelica's Reference-FMUs Dahlquist and BouncingBall as FMI 2.0 shared libraries
# with one internal Euler step per doStep at h = 1e-3 s (FIXED_SOLVER_STEP), gcc -O2: the
# performance issue's point of comparison, measured by the bench in the same run as ours.
#
# Usage: benches/build_reference_fmus.sh SRC OUT
#   SRC  a checkout of https://github.com/modelica/Reference-FMUs (measured: commit 1258711)
#   OUT  where Dahlquist.so and BouncingBall.so go; then REFERENCE_FMUS=OUT cargo xtask bench
# Not part of CI: the checkout comes from GitHub, which CI cannot reach.
set -eu
src=$1
out=$2
mkdir -p "$out"
for m in Dahlquist BouncingBall; do
    rm -rf "${out:?}/$m"
    cp -r "$src/$m" "$out/$m"
    sed -i 's/^#define FIXED_SOLVER_STEP .*/#define FIXED_SOLVER_STEP 1e-3/' "$out/$m/config.h"
    gcc -O2 -fPIC -shared -DFMI_VERSION=2 -DDISABLE_PREFIX -I"$out/$m" -I"$src/include" \
        "$src/src/fmi2Functions.c" "$src/src/cosimulation.c" "$out/$m/model.c" \
        -o "$out/$m.so" -lm
done
