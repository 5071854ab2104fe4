#pragma once
// The count screen of the CA-CFAR (docs/radar-processing.md §7): a necessary condition for a
// detection, on the counts themselves, before any power is looked up. A cell can be detected only
// if its count is at least `min_count` (α above count 0) and, the mean of the training powers
// being at least their geometric mean, only if its count exceeds the mean count of its training
// cells by the threshold in counts (`need_counts`). Vectorised, 32 cells at a time with AVX2
// when the CPU has it, else with SSE2 (every x86-64 has it): box sums of the counts from a prefix
// sum in 16-bit lanes, exact modulo 2¹⁶ for windows below 65,536 counts.
// With AVX2 (and AVX-512) the count screen is replaced by a power screen over the whole span:
// every cell's power approximated in floats from small tables (p̂(c) a product of two or three
// table entries, the tables' lanes indexed by the count's bits: one permute each), the training
// sums of every cell from window sums of p̂ (sums of 2^j cells, level by level), and a cell
// kept when p̂ > f·Σp̂, f the threshold over the training cells with the least and largest
// p/p̂ over every count (measured when the screen is made) and a margin for the float sums'
// rounding. The powers are within a few units in the last place of p̂, so almost only the
// detected cells pass (the exact sums decide, radar/cfar_detector.h).
// The screen only drops cells that cannot be detected; which level ran changes no detection.
// The sum screen's set-up and kernels are in cfar_sum_screen.cpp, the rest in cfar_screen.cpp.
#include <cstdint>
#include <span>
#include <vector>

namespace vw::radar {

enum class SimdLevel { kScalar, kSse2, kAvx2, kAvx512 };

// Cells [lo, hi) of a spoke (the land mask's blanked runs).
struct CellRun {
  std::uint32_t lo, hi;
};

// The best level this CPU runs (kScalar off x86-64).
SimdLevel best_simd_level();

class CfarScreen {
 public:
  // need_counts: per training cell; −∞ screens on min_count alone.
  // power_of_count: the power of each count (count 0 has 1), alpha the threshold factor.
  CfarScreen(int guard_cells, int training_cells, int min_count, double need_counts,
             const std::vector<float>& power_of_count, double alpha, SimdLevel level);
  // Takes a spoke: copies it into a zero-padded buffer with the `blanked` cells set to count 0
  // (as if the video had them so) and finds its first and last cell of at least min_count;
  // false when there is none.
  bool load(const std::uint8_t* counts, int cells, std::span<const CellRun> blanked = {});
  int first() const { return first_; }
  int last() const { return last_; }
  // The spoke's counts (cell 0 at index 0) from the padded copy.
  const std::uint8_t* counts() const { return padded_.data() + pad_; }
  // Marks the cells of [first, last] that pass: bit b of block_bits()[m] is cell
  // first + 32·m + b.
  void mark();
  const std::vector<std::uint32_t>& block_bits() const { return bits_; }
  SimdLevel level() const { return level_; }

 private:
  void mark_scalar();
  void mark_sse2();
  void mark_avx2();
  // The sum screen's tables and factors, when this level has the kernels and the law suits.
  void set_up_sum_screen(const std::vector<float>& power_of_count, double alpha);
  void mark_sums_avx2();
  void mark_sums_avx512();
  void mark_sums_avx512_window16();
  // The window sums of p̂ over the span (sums_): p̂ at level 0, then sums of 2^j cells; returns
  // the sums of t cells from each start (index 0: cell first − g − t).
  const float* window_sums(float* level0, int length, int stride);
  // sums_ with room for `floats` from a 64-byte boundary (a vector's loads and stores within
  // one cache line); its first float.
  float* aligned_sums(std::size_t floats);
  int g_, t_, min_count_;
  double need_counts_;
  SimdLevel level_;
  // Whether the vector kernels apply: the window fits 16-bit sums and the need is finite.
  bool vector_ok_ = false;
  std::int16_t inner_bound_ = 0;  // ⌊need·2t⌋, the bound of a cell whose windows are whole
  std::int16_t need_floor_ = 0;   // ⌊need⌋ ≥ −256: the bound per training cell at the ends
  bool none_pass_ = false;        // need above any count: nothing is detected
  // The sum screen: p̂(c) = (high[c >> 6]·mid[(c >> 3) & 7])·low[c & 7] with AVX2,
  // high[c >> 4]·low[c & 15] with AVX-512; a cell is kept when p̂ > factor_by_n[n]·Σp̂ over
  // its n training cells.
  bool sum_screen_ = false;
  std::vector<float> table_high_, table_mid_, table_low_;
  std::vector<float> factor_by_n_;
  std::vector<float> sums_;
  // factor_by_n of each cell of a spoke of cells_ (and beyond it), made when the length changes.
  const float* cell_factors();
  std::vector<float> cell_factors_;
  int factors_for_cells_ = -1;
  int pad_ = 0;            // zero bytes before cell 0 of the copy (a multiple of 32)
  int tail_ = 0;           // and after the last cell
  int zeroed_from_ = 0;    // the copy is zero from this cell on
  int max_offset_ = -255;  // a detected cell's count is at least its window's largest + this
  int cells_ = 0, first_ = -1, last_ = -1;
  std::vector<std::uint8_t> padded_;
  std::vector<std::uint16_t> prefix_;
  std::vector<std::uint8_t> max_levels_;
  std::vector<std::int32_t> prefix32_;
  std::vector<std::uint32_t> bits_;
};

}  // namespace vw::radar
