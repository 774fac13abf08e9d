// The output columns of the styles, built from the .def lists beside this
// file (the one source of truth; tools/columns.py reads the same files for
// the docs, the test harness and the generated scripts).
//
//   dissipation_columns.def     compute dissipation's global vector
//   profile_columns.def         compute dissipation's global array (keyword `profile`)
//   pressure_wall_columns.def   fix pressure/wall's global vector
#pragma once

namespace friction {

struct ColumnInfo {
  const char* key;          // short name (thermo/CSV key)
  const char* unit;         // in the units of the LIGGGHTS `units` command
  const char* description;
};

namespace diss {
// Per-sample quantities: c_ID[k+1] is the time mean, c_ID[kNumSample+k+1] the std dev.
enum Sample : int {
#define DISS_SAMPLE(id, key, unit, doc) id,
#define DISS_EXTRA(id, key, unit, doc)
#include "dissipation_columns.def"
#undef DISS_SAMPLE
#undef DISS_EXTRA
  kNumSample
};
// Values after the means and standard deviations: c_ID[2 kNumSample + k + 1].
enum Extra : int {
#define DISS_SAMPLE(id, key, unit, doc)
#define DISS_EXTRA(id, key, unit, doc) id,
#include "dissipation_columns.def"
#undef DISS_SAMPLE
#undef DISS_EXTRA
  kNumExtra
};
inline constexpr ColumnInfo kSampleInfo[] = {
#define DISS_SAMPLE(id, key, unit, doc) {#key, unit, doc},
#define DISS_EXTRA(id, key, unit, doc)
#include "dissipation_columns.def"
#undef DISS_SAMPLE
#undef DISS_EXTRA
};
inline constexpr ColumnInfo kExtraInfo[] = {
#define DISS_SAMPLE(id, key, unit, doc)
#define DISS_EXTRA(id, key, unit, doc) {#key, unit, doc},
#include "dissipation_columns.def"
#undef DISS_SAMPLE
#undef DISS_EXTRA
};
static_assert(sizeof(kSampleInfo) / sizeof(kSampleInfo[0]) == kNumSample, "dissipation_columns.def");
static_assert(sizeof(kExtraInfo) / sizeof(kExtraInfo[0]) == kNumExtra, "dissipation_columns.def");
inline constexpr int kVectorSize = 2 * kNumSample + kNumExtra;
}  // namespace diss

namespace profile {
// Columns of the per-bin array (rows = bins from the bottom of the layer up).
enum Column : int {
#define PROFILE_COLUMN(id, key, unit, doc) id,
#include "profile_columns.def"
#undef PROFILE_COLUMN
  kNumColumns
};
inline constexpr ColumnInfo kInfo[] = {
#define PROFILE_COLUMN(id, key, unit, doc) {#key, unit, doc},
#include "profile_columns.def"
#undef PROFILE_COLUMN
};
static_assert(sizeof(kInfo) / sizeof(kInfo[0]) == kNumColumns, "profile_columns.def");
}  // namespace profile

namespace wall {
enum Column : int {
#define WALL_COLUMN(id, key, unit, doc) id,
#include "pressure_wall_columns.def"
#undef WALL_COLUMN
  kNumColumns
};
inline constexpr ColumnInfo kInfo[] = {
#define WALL_COLUMN(id, key, unit, doc) {#key, unit, doc},
#include "pressure_wall_columns.def"
#undef WALL_COLUMN
};
static_assert(sizeof(kInfo) / sizeof(kInfo[0]) == kNumColumns, "pressure_wall_columns.def");
}  // namespace wall

}  // namespace friction
