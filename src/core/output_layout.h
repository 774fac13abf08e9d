// Named outputs: where each key of a style's output sits in its published
// layout, and the selection of keyword `values` (compute pair/local's way:
// the user lists keys, c_ID[1..n] are those keys in that order).
//
// Layouts are an API. "Layout 1" is the order the full outputs had when it
// was frozen (2026-12-22); it never changes, and keys added later are
// appended after it, never inserted:
//   compute dissipation's vector: the means of the first kLayout1Samples
//     per-sample quantities (DISS_SAMPLE), their standard deviations
//     ("KEY_std"), the first kLayout1Extras DISS_EXTRA values; then every
//     later entry of dissipation_columns.def in file order (a per-sample
//     quantity as its mean and its "_std"; an extra as its value).
//   the profile array's columns and fix pressure/wall's vector: their .def
//     order (new columns go at the end of the file).
// tests/core/layout1_keys.txt holds the frozen key order; test_output_layout
// fails when a key moves.
#pragma once

#include <string>
#include <vector>

#include "columns.h"

namespace friction {

inline constexpr int kLayout1Samples = 53;  // per-sample quantities of layout 1
inline constexpr int kLayout1Extras = 13;   // extras of layout 1
inline constexpr int kLayout1ProfileColumns = 20;
inline constexpr int kLayout1WallColumns = 14;

// One output: its keys in the published order, and the lookup of a key.
class OutputLayout {
 public:
  explicit OutputLayout(std::vector<std::string> keys) : keys_(std::move(keys)) {}
  const std::vector<std::string>& keys() const { return keys_; }
  int size() const { return static_cast<int>(keys_.size()); }
  // 0-based position of a key; "KEY:std" is the same as "KEY_std". -1 if none.
  int find(const std::string& key) const;
  // The positions of `keys` (keyword `values`); throws ArgError(keyword, ...)
  // naming an unknown or repeated key.
  std::vector<int> select(const std::vector<std::string>& keys, const std::string& keyword) const;
  // The keys after keyword args[i]: the tokens up to the first one that is a
  // keyword of the style (is_keyword) and not a key of this layout, checked
  // by select(). (fix pressure/wall's keys `pressure`, `vx`, `shear` are also
  // its keywords: they are read as keys, so `values` is best given last.)
  std::vector<std::string> keys_after(const std::vector<std::string>& args, std::size_t i,
                                      bool (*is_keyword)(const std::string&)) const;
  // "c_ID[1] mu7, c_ID[2] mu6, ..." for the log, wrapped at about `width`
  // characters; `positions` empty: every key; `prefix` e.g. "c_diss".
  std::string map_text(const std::string& prefix, const std::vector<int>& positions, int width = 100) const;

 private:
  std::vector<std::string> keys_;
};

namespace diss {
// compute dissipation's full vector (layout 1 + appended entries) and where
// each per-sample quantity's mean and standard deviation, and each extra, sit.
struct VectorLayout {
  OutputLayout layout;
  int mean_at[kNumSample];
  int std_at[kNumSample];
  int extra_at[kNumExtra];
};
const VectorLayout& vector_layout();
// The per-sample keys in .def order (the order of the statistics in restart files).
std::vector<std::string> sample_keys();
}  // namespace diss

const OutputLayout& profile_layout();        // compute dissipation's array columns
const OutputLayout& pressure_wall_layout();  // fix pressure/wall's vector

}  // namespace friction
