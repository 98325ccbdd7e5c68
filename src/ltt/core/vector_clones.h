// LTT_VECTOR_CLONES before a function definition: g++ on x86-64 compiles the function once
// per vector width (AVX-512, AVX2 and the baseline) and the loader picks the widest the
// machine has, so a portable binary still runs a hot loop at full width. Under clang (which
// builds the fuzzers), under ThreadSanitizer (a test binary built with the clones crashed
// at start-up, before its first test) and on other machines it is one portable function.
//
// Results do not depend on the choice: the project is compiled with -ffp-contract=off, so no
// clone fuses a multiply and an add, and every vector lane rounds exactly as the scalar code.
// Only loops whose iterations are independent belong here (a reduction would be reordered).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_THREAD__)
#define LTT_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define LTT_VECTOR_CLONES
#endif
