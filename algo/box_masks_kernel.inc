// algo/box_masks_kernel.inc — fcv::box_masks over FCV_LANES doubles per comparison, written once in GCC vector
// extensions and compiled per instruction set: algo/box_masks_avx2.cpp (-mavx2, 4 lanes) and
// algo/box_masks_avx512.cpp (-mavx512f, 8 lanes). A vector comparison with a NaN is false in that lane, as the
// scalar comparison is. Expects FCV_LANES, FCV_BOX_MASKS (the function's name), the types vd (FCV_LANES doubles)
// and vi (their lane masks), and lane_bits(vi) (one bit per lane); included inside namespace fcv::detail.

template <bool Upper>
void FCV_BOX_MASKS(const double* a, const double* b, std::uint32_t m, std::uint64_t base, const double* bound_a,
                   const double* bound_b, std::uint32_t nq, std::uint64_t* out) {
  for (std::uint32_t i = 0; i < nq; ++i) {
    const vd ba = vd{} + bound_a[i], bb = vd{} + bound_b[i];
    std::uint64_t mask = 0;
    for (std::uint32_t x = 0; x < m; x += FCV_LANES) {
      vd va, vb;
      __builtin_memcpy(&va, a + x, sizeof va);
      __builtin_memcpy(&vb, b + x, sizeof vb);
      const vi in = Upper ? (va < ba) & (vb < bb) : (va > ba) & (vb > bb);
      mask |= static_cast<std::uint64_t>(lane_bits(in)) << x;
    }
    out[i] = mask & base;
  }
}

template void FCV_BOX_MASKS<true>(const double*, const double*, std::uint32_t, std::uint64_t, const double*,
                                  const double*, std::uint32_t, std::uint64_t*);
template void FCV_BOX_MASKS<false>(const double*, const double*, std::uint32_t, std::uint64_t, const double*,
                                   const double*, std::uint32_t, std::uint64_t*);
