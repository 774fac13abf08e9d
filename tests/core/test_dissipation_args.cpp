// Parser of compute dissipation arguments: defaults, every keyword, errors name it.
#include <gtest/gtest.h>

#include "core/arg_error.h"
#include "core/dissipation_args.h"

#include <string>
#include <tuple>

using friction::ArgError;
using friction::parse_dissipation_args;

namespace {
std::string error_keyword(const std::vector<std::string>& a) {
  try {
    parse_dissipation_args(a);
  } catch (const ArgError& e) {
    return e.keyword();
  }
  return "<no error>";
}
}  // namespace

TEST(DissipationArgs, Defaults) {
  const auto a = parse_dissipation_args({});
  EXPECT_TRUE(a.wall_fix.empty());
  EXPECT_EQ(a.start, 0);
  EXPECT_EQ(a.every, 100);
  EXPECT_TRUE(a.tangential_damping);
  EXPECT_FALSE(a.limit_force);
}

TEST(DissipationArgs, AllKeywords) {
  const auto a = parse_dissipation_args(
      {"wall", "walls", "start", "5000", "every", "10", "tangential_damping", "off", "limitForce", "on"});
  EXPECT_EQ(a.wall_fix, "walls");
  EXPECT_EQ(a.start, 5000);
  EXPECT_EQ(a.every, 10);
  EXPECT_FALSE(a.tangential_damping);
  EXPECT_TRUE(a.limit_force);
}

TEST(DissipationArgs, ErrorsNameTheKeyword) {
  EXPECT_EQ(error_keyword({"start", "-1"}), "start");
  EXPECT_EQ(error_keyword({"start", "1.5"}), "start");
  EXPECT_EQ(error_keyword({"start"}), "start");
  EXPECT_EQ(error_keyword({"every", "0"}), "every");
  EXPECT_EQ(error_keyword({"every", "ten"}), "every");
  EXPECT_EQ(error_keyword({"wall"}), "wall");
  EXPECT_EQ(error_keyword({"tangential_damping", "maybe"}), "tangential_damping");
  EXPECT_EQ(error_keyword({"limitForce"}), "limitForce");
  EXPECT_EQ(error_keyword({"sample", "3"}), "sample");
}

TEST(DissipationArgs, LayerKeywordsAndImpactVelocity) {
  const auto g = parse_dissipation_args({"wall_groups", "bot", "top", "every", "5"});
  EXPECT_EQ(g.wall_bottom, "bot");
  EXPECT_EQ(g.wall_top, "top");
  EXPECT_TRUE(g.has_walls());
  EXPECT_EQ(g.every, 5);
  const auto l = parse_dissipation_args({"layer", "0.001", "0.02", "impact_velocity", "0.5", "profile", "10"});
  EXPECT_TRUE(l.fixed_layer);
  EXPECT_DOUBLE_EQ(l.layer_lo, 0.001);
  EXPECT_DOUBLE_EQ(l.layer_hi, 0.02);
  EXPECT_FALSE(l.has_walls());
  EXPECT_DOUBLE_EQ(l.impact_velocity, 0.5);
  EXPECT_EQ(l.profile_bins, 10);
  EXPECT_EQ(error_keyword({"layer", "0.02", "0.01"}), "layer");
  EXPECT_EQ(error_keyword({"layer", "0.02"}), "layer");
  EXPECT_EQ(error_keyword({"layer", "a", "1"}), "layer");
  EXPECT_EQ(error_keyword({"wall_groups", "bot"}), "wall_groups");
  EXPECT_EQ(error_keyword({"wall_groups", "bot", "bot"}), "wall_groups");
  EXPECT_EQ(error_keyword({"wall", "walls", "layer", "0", "1"}), "layer");
  EXPECT_EQ(error_keyword({"layer", "0", "1", "wall_groups", "a", "b"}), "wall_groups");
  EXPECT_EQ(error_keyword({"impact_velocity", "0"}), "impact_velocity");
  EXPECT_EQ(error_keyword({"impact_velocity", "-1"}), "impact_velocity");
  EXPECT_EQ(error_keyword({"profile", "0"}), "profile");
  EXPECT_EQ(error_keyword({"profile", "10001"}), "profile");
}

TEST(DissipationArgs, EachEngineNamesTheForceLimitItsWay) {
  using friction::DissipationEngine;
  const auto lmp = parse_dissipation_args({"limit_damping", "on", "tangential_damping", "on"}, DissipationEngine::kLammps);
  EXPECT_TRUE(lmp.limit_force);
  EXPECT_TRUE(lmp.tangential_damping_given);
  EXPECT_FALSE(parse_dissipation_args({}, DissipationEngine::kLammps).tangential_damping_given);
  // the other engine's name is refused with a pointer to this engine's
  for (const auto& [engine, wrong, right] :
       {std::make_tuple(DissipationEngine::kLammps, "limitForce", "limit_damping"),
        std::make_tuple(DissipationEngine::kLiggghts, "limit_damping", "limitForce")}) {
    try {
      parse_dissipation_args({wrong, "on"}, engine);
      ADD_FAILURE() << wrong << " accepted";
    } catch (const ArgError& e) {
      EXPECT_EQ(e.keyword(), wrong);
      EXPECT_NE(std::string(e.what()).find(right), std::string::npos) << e.what();
    }
  }
}

TEST(DissipationArgs, LedgerOnLiggghtsOnly) {
  using friction::DissipationEngine;
  EXPECT_FALSE(parse_dissipation_args({}).ledger);
  EXPECT_TRUE(parse_dissipation_args({"ledger", "yes", "every", "10"}).ledger);
  EXPECT_FALSE(parse_dissipation_args({"ledger", "no"}).ledger);
  EXPECT_EQ(error_keyword({"ledger", "maybe"}), "ledger");
  EXPECT_FALSE(parse_dissipation_args({"ledger", "no"}, DissipationEngine::kLammps).ledger);
  try {
    parse_dissipation_args({"ledger", "yes"}, DissipationEngine::kLammps);
    ADD_FAILURE() << "ledger yes accepted on LAMMPS";
  } catch (const ArgError& e) {
    EXPECT_EQ(e.keyword(), "ledger");
    EXPECT_NE(std::string(e.what()).find("not available on LAMMPS"), std::string::npos) << e.what();
  }
}
