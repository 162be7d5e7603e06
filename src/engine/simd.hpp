// Hot loops get an AVX2 copy beside the baseline one, picked at load time by an ifunc. The
// engine builds with -ffp-contract=off, so both copies round every float operation alike and
// give the same bits. The resolver runs before the sanitizers' runtimes start, so sanitizer
// builds keep one version.
#pragma once

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ANALOGIES_AVX2_CLONE
#else
#define ANALOGIES_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#endif
