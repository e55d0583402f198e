#ifndef GYROCOMP_CORE_NN_TARGET_CLONES_H_
#define GYROCOMP_CORE_NN_TARGET_CLONES_H_

// GYROCOMP_NN_CLONES before a function definition builds it for AVX-512 (8
// lanes), AVX2 (4 lanes) and the baseline (SSE2, 2 lanes); the widest the
// CPU has is picked at load time. Every target has fused multiply-add
// instructions, but core/nn is built with -ffp-contract=off, so no
// multiply-add is fused and each lane performs the same IEEE-754 operations
// as the scalar code: results are bit-identical whichever clone runs.
//
// Under ThreadSanitizer it expands to nothing (baseline only): the
// load-time resolver that picks a clone would run instrumented before the
// TSan runtime is initialised, and the program would crash at start.
//
// A cloned function must not be called from other translation units
// directly: clang 14 names the dispatcher differently there and the link
// fails. Call it through an ordinary member function.
#if defined(__SANITIZE_THREAD__)
#define GYROCOMP_NN_NO_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define GYROCOMP_NN_NO_CLONES
#endif
#endif
#ifdef GYROCOMP_NN_NO_CLONES
#define GYROCOMP_NN_CLONES
#else
#define GYROCOMP_NN_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif

#endif  // GYROCOMP_CORE_NN_TARGET_CLONES_H_
