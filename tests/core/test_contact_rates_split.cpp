// contact_rates_split: the per-atom / per-contact columns of compute
// dissipation/atom and /local from one contact's rates, the booking rule, the
// styles' names, and the columns' order against the frozen snapshot.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/arg_error.h"
#include "core/contact_rates_split.h"

using namespace friction;

TEST(ContactRatesSplit, ColumnsFromRates) {
  ContactRates r;
  r.gamma_n = 1.0;
  r.gamma_s_actual = 2.0;
  r.gamma_s_paper = 2.5;
  r.gamma_t_damp = 4.0;
  r.sticking_spring_power = -8.0;
  r.gamma_r = 16.0;
  r.roll_spring_power = 32.0;
  r.gamma_r_visc = 64.0;
  r.gamma_p = 128.0;
  r.gamma_tw = 256.0;
  r.gamma_tw_visc = 512.0;
  r.twist_spring_power = 1024.0;
  double c[rate::kNumColumns];
  rate_columns(r, c);
  EXPECT_EQ(c[rate::kGn], 1.0);
  EXPECT_EQ(c[rate::kGs], 2.0);
  EXPECT_EQ(c[rate::kGsPaper], 2.5);
  EXPECT_EQ(c[rate::kStick], -8.0);
  EXPECT_EQ(c[rate::kTwistSpring], 1024.0);
  // diss: the dissipations (not the paper's form, not the springs' work), as the global diss
  EXPECT_EQ(c[rate::kDiss], 1.0 + 2.0 + 4.0 + 16.0 + 64.0 + 128.0 + 256.0 + 512.0);
  EXPECT_EQ(c[rate::kWork], c[rate::kDiss] - 8.0 + 32.0 + 1024.0);
}

TEST(ContactRatesSplit, BookingHalvesAPairAndGivesAWallContactToItsGrain) {
  double c[rate::kNumColumns], a[rate::kNumColumns] = {}, b[rate::kNumColumns] = {}, w[rate::kNumColumns] = {};
  for (int k = 0; k < rate::kNumColumns; ++k) c[k] = 3.0 * (k + 1);
  book_contact(c, kPairShare, a);
  book_contact(c, kPairShare, b);
  book_contact(c, kWallShare, w);
  for (int k = 0; k < rate::kNumColumns; ++k) {
    EXPECT_EQ(a[k] + b[k], c[k]);
    EXPECT_EQ(w[k], c[k]);
  }
}

TEST(ContactRatesSplit, OutputByStyleName) {
  EXPECT_EQ(output_of_style("dissipation"), DissipationOutput::kGlobal);
  EXPECT_EQ(output_of_style("dissipation/atom"), DissipationOutput::kAtom);
  EXPECT_EQ(output_of_style("dissipation/local"), DissipationOutput::kLocal);
  EXPECT_THROW(output_of_style("dissipation/chunk"), ArgError);
}

TEST(ContactRatesSplit, ColumnsKeepTheirFrozenOrder) {
  std::ifstream f(FRICTION_LAYOUT1_KEYS);
  std::vector<std::string> frozen;
  std::string line;
  bool inside = false;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      inside = line == "[compute dissipation/atom columns]";
      continue;
    }
    if (inside) frozen.push_back(line);
  }
  ASSERT_FALSE(frozen.empty());
  ASSERT_GE(rate::kNumColumns, static_cast<int>(frozen.size())) << "columns were removed";
  for (std::size_t k = 0; k < frozen.size(); ++k) EXPECT_EQ(rate::kInfo[k].key, frozen[k]) << "position " << k + 1;
}
