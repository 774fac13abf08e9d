// compute dissipation/atom and dissipation/local (engine-independent): one
// contact's full-step rates (contact_power.h) as the columns of
// contact_rate_columns.def, and the rule that books a contact on its grains.
//
//   rate_columns(r, cols)      the contact's columns [energy/time], positive
//                              when the contact takes energy out of the motion
//   book_contact(cols, share, row)   row += share * cols
//
// The rule: a grain-grain contact's columns go half to each of its two grains
// (kPairShare), a wall contact's (fix wall/gran) all to its grain
// (kWallShare), so the columns summed over all grains equal the sums over the
// contacts, which the global vector holds.
#pragma once

#include <string>
#include <vector>

#include "columns.h"
#include "contact_power.h"

namespace friction {

namespace rate {
enum Column : int {
#define RATE_COLUMN(id, key, unit, doc, global) id,
#include "contact_rate_columns.def"
#undef RATE_COLUMN
  kNumColumns
};
inline constexpr ColumnInfo kInfo[] = {
#define RATE_COLUMN(id, key, unit, doc, global) {#key, unit, doc},
#include "contact_rate_columns.def"
#undef RATE_COLUMN
};
static_assert(sizeof(kInfo) / sizeof(kInfo[0]) == kNumColumns, "contact_rate_columns.def");
// dissipation/local's rows: tag i, tag j (0: a wall), then the rate columns
inline constexpr int kLocalTagColumns = 2;
inline constexpr int kLocalColumns = kLocalTagColumns + kNumColumns;
}  // namespace rate

inline constexpr double kPairShare = 0.5;  // each grain of a grain-grain contact
inline constexpr double kWallShare = 1.0;  // the grain of a wall contact

// The keys of dissipation/atom's columns, and of dissipation/local's (i, j, then the same).
std::vector<std::string> rate_keys();
std::vector<std::string> local_keys();

void rate_columns(const ContactRates& r, double out[rate::kNumColumns]);
void book_contact(const double cols[rate::kNumColumns], double share, double* row);

// Which outputs a style of the compute publishes, from its style name:
// "dissipation" the global vector (and array); "dissipation/atom" also the
// per-atom array; "dissipation/local" also the local array. Throws ArgError
// for another name.
enum class DissipationOutput { kGlobal, kAtom, kLocal };
DissipationOutput output_of_style(const std::string& style);

// Receives each wall contact a sample counts (GranWallSums::add_contact):
// the grain's local index and the contact's full-step rates.
class WallContactSink {
 public:
  virtual ~WallContactSink() = default;
  virtual void wall_contact(int grain, const ContactRates& r) = 0;
};

}  // namespace friction
