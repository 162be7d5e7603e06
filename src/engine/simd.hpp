// Hot loops get an AVX2 copy beside the baseline one, picked at load time by an ifunc. The
// engine builds with -ffp-contract=off, so both copies round every float operation alike and
// give the same bits. The resolver runs before the sanitizers' runtimes start, so sanitizer
// builds keep one version, and so do clang's (scripts/fuzz.sh): clang 14 emits no body for a
// member function's clones (PcaProjection::project: an undefined reference at link time).
#pragma once

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__clang__)
#define ANALOGIES_AVX2_CLONE
#else
#define ANALOGIES_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#endif

namespace analogies {

// Eight floats, for loops written lane by lane (GCC's vector extension). Their storage must be
// 32-byte aligned: cv::Mat rows of a multiple of 32 bytes are.
using Lanes = float __attribute__((vector_size(32)));
constexpr int kLanes = 8;

}  // namespace analogies
