// algo/findints_simd.hpp — the dual-point loop of the float FINDINTS (thesis ch. IV §4.3), several points at a
// time. Not a method; no contract of its own. One kernel source, algo/findints_kernel.inc, is compiled twice:
// algo/findints_simd.cpp with -mavx2 (4 lanes) and algo/findints_simd512.cpp with -mavx512f (8 lanes), never
// with -mfma (-ffp-contract=off holds there too). Callers pick one by fcv::simd_level() (algo/box_masks.hpp) and
// fall back to the scalar loop of findints_algorithm.hpp on a processor without AVX2. A kernel performs, lane by
// lane, the same IEEE operations in the same order as the scalar loop, so every path gives the same bits
// (tests/test_findints_paths.cpp runs them all on every corpus object).
#pragma once
#include <cstdint>

namespace fcv::flt::simd {

// The per-anchor frame of FINDINTS: the rows of T (eq. 4.1) and the dual points A = Ω(T w_a), B = Ω(T w_b).
struct Frame {
  double tx[3], ty[3], tz[3];
  double ax, ay, bx, by;
  bool corrected;  // a zero dual point's direction is −(v_x, v_y) (findints-corrected), else +(v_x, v_y)
};

// For q in [begin, end): v = T w_q, the dual point (or a zero point's direction) d, and
//   alpha[q] = fatan2(|d_x − A_x|, −(d_y − A_y)),  beta[q] = fatan2(|d_x − B_x|, d_y − B_y)
// (the origin instead of A, B for a zero point), code[q] = the bucket (0 L−, 1 R−, 2 L+, 3 R+, 4 L0, 5 R0, −1
// neglected). wx, wy, wz: the wrenches, readable up to index end + 3. Where an angle's arguments are zero,
// infinite or NaN (fatan2's special cases) the kernel leaves that q to the caller: it returns the number of such
// q and writes them to `redo`.
// wx, wy, wz, alpha, beta: readable and writable up to index end + 7.
std::uint32_t dual_angles_avx2(const Frame& f, const double* wx, const double* wy, const double* wz,
                               std::uint32_t begin, std::uint32_t end, double* alpha, double* beta, std::int8_t* code,
                               std::uint32_t* redo);
std::uint32_t dual_angles_avx512(const Frame& f, const double* wx, const double* wy, const double* wz,
                                 std::uint32_t begin, std::uint32_t end, double* alpha, double* beta,
                                 std::int8_t* code, std::uint32_t* redo);

}  // namespace fcv::flt::simd
