#include "contact_rates_split.h"

#include "arg_error.h"

namespace friction {

std::vector<std::string> rate_keys() {
  std::vector<std::string> keys;
  for (const ColumnInfo& c : rate::kInfo) keys.push_back(c.key);
  return keys;
}

std::vector<std::string> local_keys() {
  std::vector<std::string> keys = {"i", "j"};
  for (const ColumnInfo& c : rate::kInfo) keys.push_back(c.key);
  return keys;
}

void rate_columns(const ContactRates& r, double out[rate::kNumColumns]) {
  using namespace rate;
  out[kGn] = r.gamma_n;
  out[kGs] = r.gamma_s_actual;
  out[kGsPaper] = r.gamma_s_paper;
  out[kGt] = r.gamma_t_damp;
  out[kStick] = r.sticking_spring_power;
  out[kGr] = r.gamma_r;
  out[kRollSpring] = r.roll_spring_power;
  out[kGrVisc] = r.gamma_r_visc;
  out[kGp] = r.gamma_p;
  out[kGtw] = r.gamma_tw;
  out[kGtwVisc] = r.gamma_tw_visc;
  out[kTwistSpring] = r.twist_spring_power;
  // the global diss's sum (friction_law.cpp), without the events between samples (jkr pull-offs)
  out[kDiss] = r.gamma_n + r.gamma_s_actual + r.gamma_t_damp + r.gamma_r + r.gamma_p + r.gamma_r_visc + r.gamma_tw +
               r.gamma_tw_visc;
  out[kWork] = out[kDiss] + r.sticking_spring_power + r.roll_spring_power + r.twist_spring_power;
}

void book_contact(const double cols[rate::kNumColumns], double share, double* row) {
  for (int k = 0; k < rate::kNumColumns; ++k) row[k] += share * cols[k];
}

DissipationOutput output_of_style(const std::string& style) {
  if (style == "dissipation") return DissipationOutput::kGlobal;
  if (style == "dissipation/atom") return DissipationOutput::kAtom;
  if (style == "dissipation/local") return DissipationOutput::kLocal;
  throw ArgError("style", "'" + style + "' is not a style of this compute (dissipation, dissipation/atom, "
                          "dissipation/local)");
}

}  // namespace friction
