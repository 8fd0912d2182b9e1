#!/usr/bin/env bash
# header_compile.sh SPHGEN CC CASE1 CASE2
# The generated sph_options.h is usable as "#if SPH_KERNEL == SPH_KERNEL_..."
# under -Wundef -Werror, and says what Case1 and Case2 select.
set -u
sphgen=$1 cc=$2 case1=$3 case2=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
probe() { # probe DIR EXPECTATIONS...
    local dir=$1; shift
    {
        echo '#include "sph_options.h"'
        for e in "$@"; do printf '#if !(%s)\n#error "expected %s"\n#endif\n' "$e" "$e"; done
        echo '#if SPH_KERNEL_MISSPELT == 1'
        echo '#endif'
        echo 'int main(void) { return 0; }'
    } > "$dir/probe.c"
}
mkdir "$work/c1" "$work/c2"
(cd "$work/c1" && "$sphgen" -q "$case1") || { echo "FAIL: sphgen $case1"; exit 1; }
(cd "$work/c2" && "$sphgen" -q "$case2") || { echo "FAIL: sphgen $case2"; exit 1; }
probe "$work/c1" "SPH_KERNEL == SPH_KERNEL_WENDLAND" "SPH_INTEGRATOR == SPH_INTEGRATOR_PREDICTOR_CORRECTOR" \
    "SPH_DENSITY_FILTER == SPH_DENSITY_FILTER_MLS" "SPH_FILTER_PERIOD == 30" \
    "SPH_VISCOSITY == SPH_VISCOSITY_ARTIFICIAL" "SPH_EOS == SPH_EOS_TAIT" \
    "SPH_BOUNDARY == SPH_BOUNDARY_DYNAMIC" "SPH_DBC_PERIOD == 15" "SPH_RIEMANN == SPH_RIEMANN_NONE" \
    "SPH_KERNEL_CORRECTION == SPH_KERNEL_CORRECTION_NONE" "SPH_GATE == 0" "SPH_MOVING_OBJECTS == 0" \
    "SPH_PRECISION_XZ == SPH_PRECISION_XZ_SINGLE" "SPH_PERIODIC_X == 0"
probe "$work/c2" "SPH_KERNEL == SPH_KERNEL_CUBIC" "SPH_DENSITY_FILTER == SPH_DENSITY_FILTER_NONE" \
    "SPH_FILTER_PERIOD == 0" "SPH_DBC_PERIOD == 1" "SPH_GATE == 1" "SPH_MOVING_OBJECTS == 1" \
    "SPH_FLOATING_BODIES == 0"
for d in c1 c2; do
    # the probe's misspelt name must be caught by -Wundef: first without it
    sed -i '/SPH_KERNEL_MISSPELT/,+1d' "$work/$d/probe.c"
    if ! "$cc" -std=c11 -Wall -Wundef -Werror -I"$work/$d" -o "$work/$d/probe" "$work/$d/probe.c"; then
        echo "FAIL: $d/sph_options.h does not compile or does not hold the expected options"
        cat "$work/$d/sph_options.h"
        fail=1
    fi
done
# a misspelt option name is a compile error under -Wundef
printf '#include "sph_options.h"\n#if SPH_KERNAL == SPH_KERNEL_WENDLAND\n#endif\nint main(void){return 0;}\n' > "$work/c1/typo.c"
if "$cc" -std=c11 -Wundef -Werror -I"$work/c1" -o "$work/c1/typo" "$work/c1/typo.c" 2> /dev/null; then
    echo "FAIL: a misspelt option compiled"
    fail=1
fi
[ $fail -eq 0 ] && echo "ok: sph_options.h of Case1 and Case2 compile under -Wundef and hold their options"
exit $fail
