#pragma once
// SEEDTWIN_VECTOR_CLONES before a function with a vector loop compiles it three times, for the
// baseline x86-64 (SSE2, 2 doubles per vector), for AVX2 (4 doubles and hardware gathers) and
// for AVX-512F (8 doubles, masked gathers), and picks the clone the processor supports when the
// program starts (GCC function multiversioning). The clones give the same results bit for bit:
// the build has no FMA contraction (-ffp-contract=off), neither AVX2 nor AVX-512F implies FMA
// in GCC, and IEEE sqrt, division, multiplication and addition round the same in every vector
// width. Without GCC on x86-64 it is empty (one baseline build). The AVX-512 clone gained 5-6 %
// on the sphere workload on an AMD EPYC with AVX-512 (docs/soil.md, 18 Dec 2026); on the
// earlier, AVX2-only development machine it could not be chosen.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) &&                             \
    !defined(SEEDTWIN_NO_VECTOR_CLONES)
#define SEEDTWIN_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SEEDTWIN_VECTOR_CLONES
#endif
