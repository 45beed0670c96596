// Vectors of doubles for the hottest loops (GCC vector extensions), and whether this processor runs AVX2.
// Each lane computes what a scalar loop would, operation for operation (-ffp-contract=off: no fused multiply-add),
// so the results are the same at any width; the width is only a matter of speed.
#pragma once

#include <cstdint>

namespace evonav::io {

// kWidth doubles (Lanes) and the all-ones or all-zeros lanes of their comparisons (Bits). (GCC drops vector_size
// when the size depends on a template parameter, hence one specialisation per width.)
template <int kWidth>
struct Vectors;
template <>
struct Vectors<2> {  // SSE2: every x86-64
  using Lanes = double __attribute__((vector_size(16)));
  using Bits = std::int64_t __attribute__((vector_size(16)));
};
template <>
struct Vectors<4> {  // AVX2
  using Lanes = double __attribute__((vector_size(32)));
  using Bits = std::int64_t __attribute__((vector_size(32)));
};

// Whether code compiled with [[gnu::target("avx2")]] can run here (false off x86-64).
bool has_avx2();

// Doubles per vector in the vector loops (the CPNC winner search, the scan of the target cones): 4 where the
// processor has AVX2, else 2 (SSE2). The results are the same at either width; set_vector_width(2) forces SSE2
// (tests, benchmarks) and returns false if `lanes` is not available here (the width stays). Process-wide.
int vector_width();
bool set_vector_width(int lanes);

}  // namespace evonav::io
