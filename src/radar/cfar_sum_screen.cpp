// The sum screen of the CA-CFAR (radar/cfar_screen.h): p̂ from small tables, window sums of p̂,
// a cell kept when p̂ > f·Σp̂. Its set-up and its AVX2 and AVX-512 kernels; the count screen
// and the loading of a spoke are in cfar_screen.cpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "radar/cfar_screen.h"
#include "radar/x86_intrinsics.h"

namespace vw::radar {

void CfarScreen::set_up_sum_screen(const std::vector<float>& power_of_count, double alpha) {
  const int levels = static_cast<int>(power_of_count.size());
  const int n = 2 * t_;
  // The sum screen (radar/cfar_screen.h): the tables from the power table itself (p(0) = 1), so
  // that p̂ is p within a few roundings for an exponential law (any law stays correct: ρ is
  // measured).
  const double top = levels > 1 ? static_cast<double>(power_of_count.back()) : 0.0;
  if (level_ >= SimdLevel::kAvx2 && levels == 256 && power_of_count[0] == 1.0f && top > 1.0 &&
      top < 1e30 && alpha >= 1.0) {
    const bool wide = level_ == SimdLevel::kAvx512;
    auto entry = [&](int c) { return power_of_count[static_cast<std::size_t>(c)]; };
    if (wide) {
      for (int k = 0; k < 16; ++k) {
        table_high_.push_back(entry(16 * k));
        table_low_.push_back(entry(k));
      }
    } else {
      for (int k = 0; k < 8; ++k) {
        table_high_.push_back(entry(std::min(255, 64 * k)));
        table_mid_.push_back(entry(8 * k));
        table_low_.push_back(entry(k));
      }
    }
    double rho_lo = std::numeric_limits<double>::infinity(), rho_hi = 0;  // of p / p̂
    for (int c = 0; c < levels; ++c) {
      // In float, in the kernels' order.
      const float approximate = wide ? table_high_[static_cast<std::size_t>(c >> 4)] *
                                           table_low_[static_cast<std::size_t>(c & 15)]
                                     : (table_high_[static_cast<std::size_t>(c >> 6)] *
                                        table_mid_[static_cast<std::size_t>((c >> 3) & 7)]) *
                                           table_low_[static_cast<std::size_t>(c & 7)];
      const double ratio = static_cast<double>(entry(c)) / static_cast<double>(approximate);
      rho_lo = std::min(rho_lo, ratio);
      rho_hi = std::max(rho_hi, ratio);
    }
    // Detected ⇒ p > α·Σp/n ⇒ p̂ > α·ρ_lo/(n·ρ_hi)·Σp̂; the float sums (at most 16 additions
    // deep for t ≤ 64, each rounding up by at most 2⁻²⁴) and the product with the factor stay
    // far inside the margin of 10⁻⁵.
    factor_by_n_.assign(static_cast<std::size_t>(n + 1),
                        std::numeric_limits<float>::infinity());  // n = 0: never detected
    bool finite = true;
    for (int cells = 1; cells <= n; ++cells) {
      const double factor = alpha * rho_lo / (cells * rho_hi) * (1.0 - 1e-5);
      const float rounded = std::nextafter(static_cast<float>(factor), 0.0f);
      finite = finite && std::isfinite(factor) && std::isfinite(rounded) && rounded > 0 &&
               static_cast<double>(rounded) <= factor;
      factor_by_n_[static_cast<std::size_t>(cells)] = rounded;
    }
    sum_screen_ = finite && rho_lo > 0.5 && rho_hi < 2.0;
  }
}

#if defined(VW_X86_INTRINSICS)

// The window sums of the sum screen, shared by both widths: p̂ of the span [first − g − t, …)
// is at level 0 of sums_ (the caller fills it), level j holds the sums of 2^j cells from each
// start; the sums of t cells are the levels of t's bits one after the other.
__attribute__((target("avx2"))) const float* CfarScreen::window_sums(float* level0, int length,
                                                                     int stride) {
  int top = 1, levels = 0;
  while (2 * top <= t_) {
    top *= 2;
    ++levels;
  }
  // Level j is right for the starts below stride − 2^j + 1 (each reads the level below 2^(j−1)
  // further on); the reads up to length + t stay inside that.
  const int computed = length + 64;
  for (int j = 1, width = 1; j <= levels; ++j, width *= 2) {
    const float* below = level0 + static_cast<std::size_t>(stride) * (j - 1);
    float* next = level0 + static_cast<std::size_t>(stride) * j;
    for (int k = 0; k < computed; k += 8)
      _mm256_storeu_ps(
          next + k, _mm256_add_ps(_mm256_loadu_ps(below + k), _mm256_loadu_ps(below + k + width)));
  }
  const float* whole = level0 + static_cast<std::size_t>(stride) * levels;
  if (top == t_) return whole;
  float* out = level0 + static_cast<std::size_t>(stride) * (levels + 1);
  for (int k = 0; k < length; k += 8) {
    __m256 sum = _mm256_loadu_ps(whole + k);
    int offset = top;
    for (int j = levels - 1; j >= 0; --j) {
      if (((t_ >> j) & 1) == 0) continue;
      sum = _mm256_add_ps(
          sum, _mm256_loadu_ps(level0 + static_cast<std::size_t>(stride) * j + k + offset));
      offset += 1 << j;
    }
    _mm256_storeu_ps(out + k, sum);
  }
  return out;
}

namespace {

// The distance between two levels of sums_, at least `floats`: 4 KiB less 128 bytes modulo
// 4 KiB, so that a level's load is never taken for one of the last stores to the next level
// (the CPU matches a load to the stores in flight by the address's low 12 bits: 4K aliasing);
// the store of the same low bits lies 31 vectors of 128 bytes back.
int level_stride(int floats) {
  constexpr int kPage = 1024, kBack = 32;  // in floats
  return (floats + kBack + kPage - 1) / kPage * kPage - kBack;
}

// The number of training cells of cell i of a spoke of `cells`.
int training_count(int i, int g, int t, int cells) {
  return std::clamp(i - g, 0, t) + std::clamp(cells - i - g - 1, 0, t);
}

}  // namespace

float* CfarScreen::aligned_sums(std::size_t floats) {
  sums_.resize(floats + 16);
  const auto misaligned = reinterpret_cast<std::uintptr_t>(sums_.data()) % 64;
  return sums_.data() + (misaligned == 0 ? 0 : (64 - misaligned) / sizeof(float));
}

const float* CfarScreen::cell_factors() {
  if (factors_for_cells_ != cells_) {
    factors_for_cells_ = cells_;
    cell_factors_.resize(static_cast<std::size_t>(cells_) + 64);
    for (int i = 0; i < cells_ + 64; ++i)
      cell_factors_[static_cast<std::size_t>(i)] =
          factor_by_n_[static_cast<std::size_t>(training_count(i, g_, t_, cells_))];
  }
  return cell_factors_.data();
}

// The sum screen with AVX2, 8 cells a vector.
__attribute__((target("avx2"))) void CfarScreen::mark_sums_avx2() {
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int g = g_, t = t_, first = first_, k0 = first - g - t;  // k0: index 0 of the sums
  const int length = (32 * blocks + 2 * g + 2 * t + 1 + 7) / 8 * 8;
  const int stride = level_stride(length + 2 * 64 + 16);
  float* level0 = aligned_sums(static_cast<std::size_t>(stride) * 9);
  const __m256 high = _mm256_loadu_ps(table_high_.data()), mid = _mm256_loadu_ps(table_mid_.data()),
               low = _mm256_loadu_ps(table_low_.data());
  // Counts are loaded only up to the spoke's end (the padded copy's tail covers the last 8);
  // the level beyond it is zeroed below.
  const int loaded = std::min(stride, (cells_ - k0 + 7) / 8 * 8);
  for (int k = 0; k < loaded; k += 8) {
    const __m256i cw =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(c + k0 + k)));
    const __m256 h = _mm256_permutevar8x32_ps(high, _mm256_srli_epi32(cw, 6));
    const __m256 m = _mm256_permutevar8x32_ps(mid, _mm256_srli_epi32(cw, 3));
    _mm256_storeu_ps(level0 + k,
                     _mm256_mul_ps(_mm256_mul_ps(h, m), _mm256_permutevar8x32_ps(low, cw)));
  }
  // Beyond the spoke's ends there are no training cells: p̂ = 0 there.
  for (int k = 0; k < std::min(stride, -k0); ++k) level0[k] = 0;
  for (int k = std::max(0, cells_ - k0); k < stride; ++k) level0[k] = 0;
  const float* lead = window_sums(level0, length, stride);  // cell i's at i − first
  const float* lag = lead + 2 * g + t + 1;
  const float* own = level0 + g + t;
  const float* factors = cell_factors() + first;
  const std::uint8_t* cells = c + first;
  const __m256i below = _mm256_set1_epi32(min_count_ - 1);
  std::uint32_t* words = bits_.data();
  for (int m = 0; m < blocks; ++m) {
    std::uint32_t word = 0;
    for (int q = 0; q < 4; ++q) {
      const int at = 32 * m + 8 * q;
      const __m256 sum = _mm256_add_ps(_mm256_loadu_ps(lead + at), _mm256_loadu_ps(lag + at));
      const __m256 above = _mm256_cmp_ps(
          _mm256_loadu_ps(own + at), _mm256_mul_ps(_mm256_loadu_ps(factors + at), sum), _CMP_GT_OQ);
      const __m256i cw =
          _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(cells + at)));
      const __m256 keep = _mm256_and_ps(above, _mm256_castsi256_ps(_mm256_cmpgt_epi32(cw, below)));
      word |= static_cast<std::uint32_t>(_mm256_movemask_ps(keep)) << (8 * q);
    }
    words[m] = word;
  }
}

namespace {

// Lanes [shift, 16) of a, then [0, shift) of b: the 16 floats `shift` on from a's first.
template <int Shift>
__attribute__((target("avx512f"))) inline __m512 floats_on(__m512 a, __m512 b) {
  return _mm512_castsi512_ps(
      _mm512_alignr_epi32(_mm512_castps_si512(b), _mm512_castps_si512(a), Shift));
}

// next[u] = below[u] + below[u + Width] for the `vectors` vectors of 16 from u = 0. Only whole
// vectors where they were stored are loaded (a load across two recent stores waits for them).
template <int Width>
__attribute__((target("avx512f"))) void add_floats_on(const float* below, float* next,
                                                      int vectors) {
  for (int v = 0; v < vectors; ++v) {
    const float* at = below + 16 * v;
    const __m512 a = _mm512_loadu_ps(at);
    __m512 on;
    if constexpr (Width < 16)
      on = floats_on<Width>(a, _mm512_loadu_ps(at + 16));
    else
      on = _mm512_loadu_ps(at + Width);
    _mm512_storeu_ps(next + 16 * v, _mm512_add_ps(a, on));
  }
}

// The 16 floats from base + offset (offset ≥ 0) from the two whole vectors they lie in; `lanes`
// holds lane + offset % 16.
struct FloatsAt {
  int vector;
  __m512i lanes;
};

__attribute__((target("avx512f"))) FloatsAt floats_at(int offset) {
  return {offset / 16,
          _mm512_add_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                           _mm512_set1_epi32(offset % 16))};
}

__attribute__((target("avx512f"))) inline __m512 load_at(const float* base, int v,
                                                         const FloatsAt& at) {
  const float* q = base + 16 * (v + at.vector);
  return _mm512_permutex2var_ps(_mm512_loadu_ps(q), at.lanes, _mm512_loadu_ps(q + 16));
}

// p̂ of vector v of the span (from the span's counts), stored at level 0 and returned; beyond the
// spoke's ends 0 (there are no training cells there).
struct PowerTables {
  const std::uint8_t* counts;  // of the span's first cell
  float* level0;
  int first_cell;  // the span's first cell in the spoke
  __m512 high, low;
  __m512i lane, spoke_cells;
};

__attribute__((target("avx512f"))) inline __m512 powers_of(const PowerTables& q, int v) {
  const __m512i cw =
      _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q.counts + 16 * v)));
  const __m512i cell = _mm512_add_epi32(_mm512_set1_epi32(q.first_cell + 16 * v), q.lane);
  const __mmask16 inside = _mm512_cmplt_epu32_mask(cell, q.spoke_cells);
  return _mm512_maskz_mul_ps(inside, _mm512_permutexvar_ps(_mm512_srli_epi32(cw, 4), q.high),
                             _mm512_permutexvar_ps(cw, q.low));
}

__attribute__((target("avx512f"))) inline __m512 powers_of_vector(const PowerTables& q, int v) {
  const __m512 x = powers_of(q, v);
  _mm512_storeu_ps(q.level0 + 16 * v, x);
  return x;
}

}  // namespace

// The sum screen with AVX-512 for the usual window (16 training cells, at most 7 guard cells), all
// in registers: as p̂ comes, the sums of 2, 4, 8 and 16 cells (vector u of each level from
// vectors u and u + 1 of the one below, one vector later each), and each vector of cells tested
// as soon as its lag window's sums are there. The same float operations as level by level, so
// the same cells pass.
__attribute__((target("avx512f,avx2"))) void CfarScreen::mark_sums_avx512_window16() {
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int g = g_, first = first_, k0 = first - g - 16;  // k0: the first cell of p̂'s vector 0
  const __m512 high = _mm512_loadu_ps(table_high_.data()), low = _mm512_loadu_ps(table_low_.data());
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const PowerTables tables{c + k0, nullptr, k0, high, low, lane, _mm512_set1_epi32(cells_)};
  // Cell first + 16·v + j: its lead window's sum is lane j of the sums' vector v; its lag
  // window's starts 2g + 17 cells on, its own p̂ g + 16 on: for g ≤ 7 both one vector on, taken
  // from that vector and the next by their lanes.
  const FloatsAt lag = floats_at(2 * g + 17), own = floats_at(g + 16);
  const float* factors = cell_factors() + first;
  const std::uint8_t* cells = c + first;
  const __m512i below = _mm512_set1_epi32(min_count_ - 1);
  std::uint32_t* words = bits_.data();
  const int tests = 2 * blocks;  // vectors of 16 cells from `first`
  // p̂'s vectors u − 1 … u − 5 and the sums' vectors u − 5, u − 6 at the start of step u.
  __m512 x1 = powers_of(tables, 0), x2 = x1, x3 = x1, x4 = x1, x5 = x1;
  __m512 w5 = x1, w6 = x1;
  __m512 s2 = x1, s4 = x1, s8 = x1;  // sums of 2, 4, 8 cells: vectors u − 2, u − 3, u − 4
  std::uint32_t word = 0;
  for (int u = 1; u < tests + 6; ++u) {
    const __m512 x = powers_of(tables, u);
    const __m512 s2_next = _mm512_add_ps(x1, floats_on<1>(x1, x));  // vector u − 1
    if (u >= 2) {
      const __m512 s4_next = _mm512_add_ps(s2, floats_on<2>(s2, s2_next));  // u − 2
      if (u >= 3) {
        const __m512 s8_next = _mm512_add_ps(s4, floats_on<4>(s4, s4_next));  // u − 3
        if (u >= 4) {
          const __m512 w4 = _mm512_add_ps(s8, floats_on<8>(s8, s8_next));  // sums of 16, u − 4
          if (u >= 6) {  // test vector v = u − 6
            const int v = u - 6;
            const __m512 sum = _mm512_add_ps(w6, _mm512_permutex2var_ps(w5, lag.lanes, w4));
            const __mmask16 above = _mm512_cmp_ps_mask(
                _mm512_permutex2var_ps(x5, own.lanes, x4),
                _mm512_mul_ps(_mm512_loadu_ps(factors + 16 * v), sum), _CMP_GT_OQ);
            const __m512i cw = _mm512_cvtepu8_epi32(
                _mm_loadu_si128(reinterpret_cast<const __m128i*>(cells + 16 * v)));
            const auto passed =
                static_cast<std::uint32_t>(_mm512_mask_cmpgt_epi32_mask(above, cw, below));
            if (v % 2 == 0) {
              word = passed;
            } else {
              words[v / 2] = word | passed << 16;
            }
          }
          w6 = w5;
          w5 = w4;
        }
        s8 = s8_next;
      }
      s4 = s4_next;
    }
    s2 = s2_next;
    x5 = x4;
    x4 = x3;
    x3 = x2;
    x2 = x1;
    x1 = x;
  }
}

// The sum screen with AVX-512, 16 cells a vector, p̂ from two 16-entry tables; the window sums
// level by level as in window_sums, with whole-vector loads only (the usual window all in
// registers, above).
__attribute__((target("avx512f,avx2"))) void CfarScreen::mark_sums_avx512() {
  if (t_ == 16 && g_ <= 7) return mark_sums_avx512_window16();
  const std::uint8_t* c = counts();
  const int blocks = static_cast<int>(bits_.size());
  const int g = g_, t = t_, first = first_, k0 = first - g - t;  // k0: index 0 of the sums
  int top = 1, levels = 0;
  while (2 * top <= t) {
    top *= 2;
    ++levels;
  }
  // Vectors of window sums the test reads (the last one through a permute's second vector),
  // and of level 0, with room for every level's reach beyond (one vector each, two for 32
  // cells) and the combination's for t's other bits (reading up to t − 1 cells on).
  const int sum_vectors = (32 * blocks + 2 * g + t + 1 + 15) / 16 + 1;
  const int vectors0 = sum_vectors + levels + (levels >= 6 ? 1 : 0) + (t - 1) / 16 + 1;
  const int stride = level_stride(16 * vectors0 + 16);
  float* level0 = aligned_sums(static_cast<std::size_t>(stride) * (levels + 2));
  const __m512 high = _mm512_loadu_ps(table_high_.data()), low = _mm512_loadu_ps(table_low_.data());
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i spoke_cells = _mm512_set1_epi32(cells_);
  const PowerTables tables{c + k0, level0, k0, high, low, lane, spoke_cells};
  for (int v = 0; v < vectors0; ++v) powers_of_vector(tables, v);
  int vectors = vectors0;
  for (int j = 1; j <= levels; ++j) {
    const float* below = level0 + static_cast<std::size_t>(stride) * (j - 1);
    float* next = level0 + static_cast<std::size_t>(stride) * j;
    vectors -= j == 6 ? 2 : 1;  // a level is right where the one below is, its width on
    switch (j) {
      case 1:
        add_floats_on<1>(below, next, vectors);
        break;
      case 2:
        add_floats_on<2>(below, next, vectors);
        break;
      case 3:
        add_floats_on<4>(below, next, vectors);
        break;
      case 4:
        add_floats_on<8>(below, next, vectors);
        break;
      case 5:
        add_floats_on<16>(below, next, vectors);
        break;
      default:
        add_floats_on<32>(below, next, vectors);
        break;
    }
  }
  const float* sums = level0 + static_cast<std::size_t>(stride) * levels;
  if (top != t) {  // t's other bits, each level on from where the ones before end
    float* out = level0 + static_cast<std::size_t>(stride) * (levels + 1);
    for (int v = 0; v < sum_vectors; ++v) {
      __m512 sum = _mm512_loadu_ps(sums + 16 * v);
      for (int j = levels - 1, offset = top; j >= 0; --j) {
        if (((t >> j) & 1) == 0) continue;
        sum = _mm512_add_ps(
            sum, load_at(level0 + static_cast<std::size_t>(stride) * j, v, floats_at(offset)));
        offset += 1 << j;
      }
      _mm512_storeu_ps(out + 16 * v, sum);
    }
    sums = out;
  }
  const FloatsAt lag = floats_at(2 * g + t + 1), own = floats_at(g + t);
  const float* factors = cell_factors() + first;
  const std::uint8_t* cells = c + first;
  const __m512i below = _mm512_set1_epi32(min_count_ - 1);
  std::uint32_t* words = bits_.data();
  for (int m = 0; m < blocks; ++m) {
    std::uint32_t word = 0;
    for (int q = 0; q < 2; ++q) {
      const int v = 2 * m + q;
      const __m512 sum = _mm512_add_ps(_mm512_loadu_ps(sums + 16 * v), load_at(sums, v, lag));
      const __mmask16 above =
          _mm512_cmp_ps_mask(load_at(level0, v, own),
                             _mm512_mul_ps(_mm512_loadu_ps(factors + 16 * v), sum), _CMP_GT_OQ);
      const __m512i cw =
          _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(cells + 16 * v)));
      word |= static_cast<std::uint32_t>(_mm512_mask_cmpgt_epi32_mask(above, cw, below))
              << (16 * q);
    }
    words[m] = word;
  }
}

#endif

}  // namespace vw::radar
