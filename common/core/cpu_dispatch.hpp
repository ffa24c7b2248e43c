#pragma once
/// Function multi-versioning for the hot numeric kernels. On GCC for x86-64 the attribute compiles the
/// function it precedes twice, for the named instruction set and the baseline, and picks one at run time
/// (ifunc); results differ at rounding level only. Elsewhere it expands to nothing: clang needs the
/// attribute on every declaration of a cloned function (a definition-only clone leaves the plain symbol
/// undefined), and other architectures have no such targets.

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
/// x86-64-v3 (AVX2 + FMA + BMI2) and baseline clones.
#define EHLB_CLONES_X86_64_V3 __attribute__((target_clones("arch=x86-64-v3", "default")))
/// AVX2 (no FMA contraction) and baseline clones.
#define EHLB_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
#else
#define EHLB_CLONES_X86_64_V3
#define EHLB_CLONES_AVX2
#endif
