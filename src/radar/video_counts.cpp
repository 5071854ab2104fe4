#include "radar/video_counts.h"

#include <atomic>

#include "radar/x86_intrinsics.h"

namespace vw::radar {

namespace {

constexpr float kDbPerLog2 = 3.0102999566f;
constexpr float kFloorPower = 1e-6f;
// fast_log2's quadratic (video_counts.h): 1 + log2(m) ≈ (k2·m + k1)·m − k0.
constexpr float kLogK2 = -0.34484843f, kLogK1 = 2.02466578f, kLogK0 = 0.67487759f;

inline std::uint8_t count_of(float p, const CountScale& s) {
  p = p > kFloorPower ? p : kFloorPower;
  float v = (kDbPerLog2 * fast_log2(p) + s.gain_db) * s.counts_per_db;
  v = v > 0.0f ? v : 0.0f;
  v = v < s.top ? v : s.top;
  return static_cast<std::uint8_t>(static_cast<int>(v));
}

// The plain loops, kept free of branches so the compiler vectorises them.
void plain_general(std::uint32_t n, const float* echo, const float* sea, const float* speckle,
                   const float* noise, const float* stc, CountScale s, std::uint8_t* out) {
  for (std::uint32_t c = 0; c < n; ++c)
    out[c] = count_of((echo[c] + sea[c] * speckle[c] + noise[c]) * stc[c], s);
}
void plain_dry(std::uint32_t n, const float* echo, const float* noise, const float* stc,
               CountScale s, std::uint8_t* out) {
  for (std::uint32_t c = 0; c < n; ++c) out[c] = count_of((echo[c] + noise[c]) * stc[c], s);
}
void plain_sea(std::uint32_t n, const float* echo, const float* sea_mean, float wind,
               const float* speckle, const float* noise, const float* stc, CountScale s,
               std::uint8_t* out) {
  for (std::uint32_t c = 0; c < n; ++c)
    out[c] = count_of((echo[c] + sea_mean[c] * wind * speckle[c] + noise[c]) * stc[c], s);
}

#ifdef VW_X86_INTRINSICS
// Eight powers to eight 32-bit counts, operation by operation as count_of.
struct Avx2Scale {
  __m256 floor_power, db_per_log2, gain_db, counts_per_db, zero, top, k2, k1, k0;
  __m256i exponent_bias, mantissa_mask, one_bits;
};

__attribute__((target("avx2"))) inline Avx2Scale avx2_scale(const CountScale& s) {
  Avx2Scale k{};
  k.floor_power = _mm256_set1_ps(kFloorPower);
  k.db_per_log2 = _mm256_set1_ps(kDbPerLog2);
  k.gain_db = _mm256_set1_ps(s.gain_db);
  k.counts_per_db = _mm256_set1_ps(s.counts_per_db);
  k.zero = _mm256_setzero_ps();
  k.top = _mm256_set1_ps(s.top);
  k.k2 = _mm256_set1_ps(kLogK2);
  k.k1 = _mm256_set1_ps(kLogK1);
  k.k0 = _mm256_set1_ps(kLogK0);
  k.exponent_bias = _mm256_set1_epi32(128);
  k.mantissa_mask = _mm256_set1_epi32(0x7FFFFF);
  k.one_bits = _mm256_set1_epi32(0x3F800000);
  return k;
}

__attribute__((target("avx2"))) inline __m256i avx2_counts(__m256 p, const Avx2Scale& k) {
  p = _mm256_max_ps(p, k.floor_power);  // p > floor ? p : floor
  const __m256i bits = _mm256_castps_si256(p);
  // (exponent − 128) as a float; p > 0 here, so the sign bit is clear and needs no mask.
  const __m256i exponent = _mm256_sub_epi32(_mm256_srli_epi32(bits, 23), k.exponent_bias);
  const __m256 e = _mm256_cvtepi32_ps(exponent);
  const __m256 m =
      _mm256_castsi256_ps(_mm256_or_si256(_mm256_and_si256(bits, k.mantissa_mask), k.one_bits));
  const __m256 poly = _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(k.k2, m), k.k1), m);
  const __m256 log2 = _mm256_sub_ps(_mm256_add_ps(e, poly), k.k0);
  __m256 v =
      _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(k.db_per_log2, log2), k.gain_db), k.counts_per_db);
  v = _mm256_max_ps(v, k.zero);  // v > 0 ? v : 0
  v = _mm256_min_ps(v, k.top);   // v < top ? v : top
  return _mm256_cvttps_epi32(v);
}

// Counts in [0, 255]: two vectors of eight to sixteen 16-bit lanes (per 128-bit half: four
// of each), then two of those to 32 bytes, put in order by one permutation.
__attribute__((target("avx2"))) inline __m256i avx2_pack16(__m256i a, __m256i b) {
  return _mm256_packs_epi32(a, b);
}
__attribute__((target("avx2"))) inline void avx2_store(__m256i ab, __m256i cd, std::uint8_t* out) {
  const __m256i abcd = _mm256_packus_epi16(ab, cd);  // a0-3 b0-3 c0-3 d0-3 | a4-7 b4-7 …
  const __m256i order = _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_permutevar8x32_epi32(abcd, order));
}

// Powers of cells [c, c + 8) of each kernel, in the plain loop's order of operations.
__attribute__((target("avx2"))) inline __m256 general_power(std::uint32_t c, const float* echo,
                                                            const float* sea, const float* speckle,
                                                            const float* noise, const float* stc) {
  const __m256 x =
      _mm256_add_ps(_mm256_loadu_ps(echo + c),
                    _mm256_mul_ps(_mm256_loadu_ps(sea + c), _mm256_loadu_ps(speckle + c)));
  return _mm256_mul_ps(_mm256_add_ps(x, _mm256_loadu_ps(noise + c)), _mm256_loadu_ps(stc + c));
}
__attribute__((target("avx2"))) inline __m256 dry_power(std::uint32_t c, const float* echo,
                                                        const float* noise, const float* stc) {
  return _mm256_mul_ps(_mm256_add_ps(_mm256_loadu_ps(echo + c), _mm256_loadu_ps(noise + c)),
                       _mm256_loadu_ps(stc + c));
}
__attribute__((target("avx2"))) inline __m256 sea_power(std::uint32_t c, const float* echo,
                                                        const float* sea_mean, __m256 wind,
                                                        const float* speckle, const float* noise,
                                                        const float* stc) {
  const __m256 clutter = _mm256_mul_ps(_mm256_mul_ps(_mm256_loadu_ps(sea_mean + c), wind),
                                       _mm256_loadu_ps(speckle + c));
  const __m256 x = _mm256_add_ps(_mm256_loadu_ps(echo + c), clutter);
  return _mm256_mul_ps(_mm256_add_ps(x, _mm256_loadu_ps(noise + c)), _mm256_loadu_ps(stc + c));
}

// The cells by 32, the rest (fewer than 32) by the plain loop.
__attribute__((target("avx2"))) void avx2_general(std::uint32_t n, const float* echo,
                                                  const float* sea, const float* speckle,
                                                  const float* noise, const float* stc,
                                                  const CountScale& s, std::uint8_t* out) {
  const Avx2Scale k = avx2_scale(s);
  std::uint32_t c = 0;
  for (; c + 32 <= n; c += 32) {
    const __m256i ab =
        avx2_pack16(avx2_counts(general_power(c, echo, sea, speckle, noise, stc), k),
                    avx2_counts(general_power(c + 8, echo, sea, speckle, noise, stc), k));
    const __m256i cd =
        avx2_pack16(avx2_counts(general_power(c + 16, echo, sea, speckle, noise, stc), k),
                    avx2_counts(general_power(c + 24, echo, sea, speckle, noise, stc), k));
    avx2_store(ab, cd, out + c);
  }
  plain_general(n - c, echo + c, sea + c, speckle + c, noise + c, stc + c, s, out + c);
}

__attribute__((target("avx2"))) void avx2_dry(std::uint32_t n, const float* echo,
                                              const float* noise, const float* stc,
                                              const CountScale& s, std::uint8_t* out) {
  const Avx2Scale k = avx2_scale(s);
  std::uint32_t c = 0;
  for (; c + 32 <= n; c += 32) {
    const __m256i ab = avx2_pack16(avx2_counts(dry_power(c, echo, noise, stc), k),
                                   avx2_counts(dry_power(c + 8, echo, noise, stc), k));
    const __m256i cd = avx2_pack16(avx2_counts(dry_power(c + 16, echo, noise, stc), k),
                                   avx2_counts(dry_power(c + 24, echo, noise, stc), k));
    avx2_store(ab, cd, out + c);
  }
  plain_dry(n - c, echo + c, noise + c, stc + c, s, out + c);
}

__attribute__((target("avx2"))) void avx2_sea(std::uint32_t n, const float* echo,
                                              const float* sea_mean, float wind,
                                              const float* speckle, const float* noise,
                                              const float* stc, const CountScale& s,
                                              std::uint8_t* out) {
  const Avx2Scale k = avx2_scale(s);
  const __m256 w = _mm256_set1_ps(wind);
  std::uint32_t c = 0;
  for (; c + 32 <= n; c += 32) {
    const __m256i ab =
        avx2_pack16(avx2_counts(sea_power(c, echo, sea_mean, w, speckle, noise, stc), k),
                    avx2_counts(sea_power(c + 8, echo, sea_mean, w, speckle, noise, stc), k));
    const __m256i cd =
        avx2_pack16(avx2_counts(sea_power(c + 16, echo, sea_mean, w, speckle, noise, stc), k),
                    avx2_counts(sea_power(c + 24, echo, sea_mean, w, speckle, noise, stc), k));
    avx2_store(ab, cd, out + c);
  }
  plain_sea(n - c, echo + c, sea_mean + c, wind, speckle + c, noise + c, stc + c, s, out + c);
}
// AVX-512: sixteen cells a vector. Its products and sums are the rounding-mode forms (round
// to nearest, as the plain loop under the default MXCSR): builtins the compiler does not fuse
// into FMA, which AVX-512F brings.
constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;

#define VW_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl")))

struct Avx512Scale {
  __m512 floor_power, db_per_log2, gain_db, counts_per_db, zero, top, k2, k1, k0;
  __m512i exponent_bias, mantissa_mask, one_bits;
};

VW_AVX512 inline Avx512Scale avx512_scale(const CountScale& s) {
  Avx512Scale k{};
  k.floor_power = _mm512_set1_ps(kFloorPower);
  k.db_per_log2 = _mm512_set1_ps(kDbPerLog2);
  k.gain_db = _mm512_set1_ps(s.gain_db);
  k.counts_per_db = _mm512_set1_ps(s.counts_per_db);
  k.zero = _mm512_setzero_ps();
  k.top = _mm512_set1_ps(s.top);
  k.k2 = _mm512_set1_ps(kLogK2);
  k.k1 = _mm512_set1_ps(kLogK1);
  k.k0 = _mm512_set1_ps(kLogK0);
  k.exponent_bias = _mm512_set1_epi32(128);
  k.mantissa_mask = _mm512_set1_epi32(0x7FFFFF);
  k.one_bits = _mm512_set1_epi32(0x3F800000);
  return k;
}

VW_AVX512 inline __m512 mul16(__m512 a, __m512 b) { return _mm512_mul_round_ps(a, b, kNearest); }
VW_AVX512 inline __m512 add16(__m512 a, __m512 b) { return _mm512_add_round_ps(a, b, kNearest); }
VW_AVX512 inline __m512 sub16(__m512 a, __m512 b) { return _mm512_sub_round_ps(a, b, kNearest); }

// Sixteen powers to sixteen counts (bytes), operation by operation as count_of.
VW_AVX512 inline __m128i avx512_counts(__m512 p, const Avx512Scale& k) {
  p = _mm512_max_ps(p, k.floor_power);  // p > floor ? p : floor
  const __m512i bits = _mm512_castps_si512(p);
  const __m512i exponent = _mm512_sub_epi32(_mm512_srli_epi32(bits, 23), k.exponent_bias);
  const __m512 e = _mm512_cvtepi32_ps(exponent);  // small integers: exact
  const __m512 m =
      _mm512_castsi512_ps(_mm512_or_si512(_mm512_and_si512(bits, k.mantissa_mask), k.one_bits));
  const __m512 poly = mul16(add16(mul16(k.k2, m), k.k1), m);
  const __m512 log2 = sub16(add16(e, poly), k.k0);
  __m512 v = mul16(add16(mul16(k.db_per_log2, log2), k.gain_db), k.counts_per_db);
  v = _mm512_max_ps(v, k.zero);                         // v > 0 ? v : 0
  v = _mm512_min_ps(v, k.top);                          // v < top ? v : top
  return _mm512_cvtepi32_epi8(_mm512_cvttps_epi32(v));  // 0…255: the low byte is the count
}

// Cells sixteen at a time, the last ones (fewer than sixteen) under a mask: the masked lanes
// load zeros and store nothing.
VW_AVX512 inline __mmask16 avx512_lanes(std::uint32_t c, std::uint32_t n) {
  return n - c >= 16 ? static_cast<__mmask16>(0xFFFF)
                     : static_cast<__mmask16>((1u << (n - c)) - 1u);
}
VW_AVX512 inline __m512 ld16(__mmask16 lanes, const float* x) {
  return _mm512_maskz_loadu_ps(lanes, x);
}

VW_AVX512 void avx512_general(std::uint32_t n, const float* echo, const float* sea,
                              const float* speckle, const float* noise, const float* stc,
                              const CountScale& s, std::uint8_t* out) {
  const Avx512Scale k = avx512_scale(s);
  for (std::uint32_t c = 0; c < n; c += 16) {
    const __mmask16 m = avx512_lanes(c, n);
    const __m512 x = add16(ld16(m, echo + c), mul16(ld16(m, sea + c), ld16(m, speckle + c)));
    const __m512 p = mul16(add16(x, ld16(m, noise + c)), ld16(m, stc + c));
    _mm_mask_storeu_epi8(out + c, m, avx512_counts(p, k));
  }
}

VW_AVX512 void avx512_dry(std::uint32_t n, const float* echo, const float* noise, const float* stc,
                          const CountScale& s, std::uint8_t* out) {
  const Avx512Scale k = avx512_scale(s);
  for (std::uint32_t c = 0; c < n; c += 16) {
    const __mmask16 m = avx512_lanes(c, n);
    const __m512 p = mul16(add16(ld16(m, echo + c), ld16(m, noise + c)), ld16(m, stc + c));
    _mm_mask_storeu_epi8(out + c, m, avx512_counts(p, k));
  }
}

VW_AVX512 void avx512_sea(std::uint32_t n, const float* echo, const float* sea_mean, float wind,
                          const float* speckle, const float* noise, const float* stc,
                          const CountScale& s, std::uint8_t* out) {
  const Avx512Scale k = avx512_scale(s);
  const __m512 w = _mm512_set1_ps(wind);
  for (std::uint32_t c = 0; c < n; c += 16) {
    const __mmask16 m = avx512_lanes(c, n);
    const __m512 clutter = mul16(mul16(ld16(m, sea_mean + c), w), ld16(m, speckle + c));
    const __m512 x = add16(ld16(m, echo + c), clutter);
    const __m512 p = mul16(add16(x, ld16(m, noise + c)), ld16(m, stc + c));
    _mm_mask_storeu_epi8(out + c, m, avx512_counts(p, k));
  }
}
#undef VW_AVX512
#endif

// The vector kernels pack with saturation: exact only for counts that fit a byte.
inline bool vector_ok(CountKernel k, const CountScale& s) {
  return k != CountKernel::kPlain && s.top <= 255.0f;
}

}  // namespace

namespace {
std::atomic<CountKernel> highest_allowed{CountKernel::kAvx512};
}  // namespace

bool count_kernel_supported(CountKernel k) {
  if (k == CountKernel::kPlain) return true;
#ifdef VW_X86_INTRINSICS
  __builtin_cpu_init();
  if (k == CountKernel::kAvx2) return __builtin_cpu_supports("avx2");
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

void limit_count_kernel(CountKernel highest) { highest_allowed = highest; }

void use_plain_count_kernel(bool plain) {
  limit_count_kernel(plain ? CountKernel::kPlain : CountKernel::kAvx512);
}

CountKernel best_count_kernel() {
  const CountKernel limit = highest_allowed;
  for (const CountKernel k : {CountKernel::kAvx512, CountKernel::kAvx2}) {
    if (k <= limit && count_kernel_supported(k)) return k;
  }
  return CountKernel::kPlain;
}

void counts_general(CountKernel k, std::uint32_t n, const float* echo, const float* sea,
                    const float* speckle, const float* noise, const float* stc, const CountScale& s,
                    std::uint8_t* out) {
#ifdef VW_X86_INTRINSICS
  if (vector_ok(k, s)) {
    if (k == CountKernel::kAvx512) return avx512_general(n, echo, sea, speckle, noise, stc, s, out);
    return avx2_general(n, echo, sea, speckle, noise, stc, s, out);
  }
#endif
  (void)k;
  plain_general(n, echo, sea, speckle, noise, stc, s, out);
}

void counts_dry(CountKernel k, std::uint32_t n, const float* echo, const float* noise,
                const float* stc, const CountScale& s, std::uint8_t* out) {
#ifdef VW_X86_INTRINSICS
  if (vector_ok(k, s)) {
    if (k == CountKernel::kAvx512) return avx512_dry(n, echo, noise, stc, s, out);
    return avx2_dry(n, echo, noise, stc, s, out);
  }
#endif
  (void)k;
  plain_dry(n, echo, noise, stc, s, out);
}

void counts_sea(CountKernel k, std::uint32_t n, const float* echo, const float* sea_mean,
                float wind, const float* speckle, const float* noise, const float* stc,
                const CountScale& s, std::uint8_t* out) {
#ifdef VW_X86_INTRINSICS
  if (vector_ok(k, s)) {
    if (k == CountKernel::kAvx512)
      return avx512_sea(n, echo, sea_mean, wind, speckle, noise, stc, s, out);
    return avx2_sea(n, echo, sea_mean, wind, speckle, noise, stc, s, out);
  }
#endif
  (void)k;
  plain_sea(n, echo, sea_mean, wind, speckle, noise, stc, s, out);
}

}  // namespace vw::radar
