// BENTHIC_CPU_DISPATCH: compiles a hot function twice, for the portable x86-64 baseline and for
// x86-64-v3 (AVX2: three-operand instructions, twice the vector width for the auto-vectoriser),
// and lets the loader pick the one this CPU runs (GCC's target_clones, an ifunc). Results are the
// same to the bit either way: -ffp-contract=off forbids fusing a*b+c, so both versions perform
// the same IEEE operations in the same order (the golden tests pass in a whole -march=x86-64-v3
// build, see docs/benchmarks.md). Empty when the whole build already targets a chosen
// instruction set (BENTHIC_ARCH), on other compilers and CPUs, and under the sanitizers.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(BENTHIC_NO_CPU_DISPATCH)
#define BENTHIC_CPU_DISPATCH __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define BENTHIC_CPU_DISPATCH
#endif
