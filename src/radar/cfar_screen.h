#pragma once
// The count screen of the CA-CFAR (docs/radar-processing.md §7): a necessary condition for a
// detection, on the counts themselves, before any power is looked up. A cell can be detected only
// if its count is at least `min_count` (α above count 0) and, the mean of the training powers
// being at least their geometric mean, only if its count exceeds the mean count of its training
// cells by the threshold in counts (`need_counts`). Vectorised, 32 cells at a time with AVX2
// when the CPU has it, else with SSE2 (every x86-64 has it): box sums of the counts from a prefix
// sum in 16-bit lanes, exact modulo 2¹⁶ for windows below 65,536 counts.
// With AVX2, the cells that pass are screened once more on an approximate power sum: each
// training power from its count's bits as a float (2^(k·c), the exponent and a linear
// mantissa: an integer multiply-add), whose ratio to the true power, ρ ≤ p/p̃, is measured over
// every count when the screen is made; the float sum's rounding is far below the margin kept.
// The screen only drops cells that cannot be detected; which level ran changes no detection.
#include <cstdint>
#include <span>
#include <vector>

namespace vw::radar {

enum class SimdLevel { kScalar, kSse2, kAvx2 };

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
  void screen_powers_avx2();
  int g_, t_, min_count_;
  double need_counts_;
  SimdLevel level_;
  // Whether the vector kernels apply: the window fits 16-bit sums and the need is finite.
  bool vector_ok_ = false;
  std::int16_t inner_bound_ = 0;  // ⌊need·2t⌋, the bound of a cell whose windows are whole
  std::int16_t need_floor_ = 0;   // ⌊need⌋ ≥ −256: the bound per training cell at the ends
  bool none_pass_ = false;        // need above any count: nothing is detected
  // The power screen: p̃(c) has the bits c·k_bits + bits of 1.0f; a cell is dropped when its
  // power is at most `prune_factor` × the float sum of p̃ over its training cells.
  bool power_screen_ = false;
  std::int32_t k_bits_ = 0;
  float prune_factor_ = 0;
  std::vector<float> power_of_count_;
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
