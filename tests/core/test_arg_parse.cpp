// Parser of fix pressure/wall arguments: every keyword, every error names it.
#include <gtest/gtest.h>

#include "core/arg_error.h"
#include "core/pressure_wall_args.h"

using friction::ArgError;
using friction::parse_pressure_wall_args;
using Args = std::vector<std::string>;

namespace {
std::string error_keyword(const Args& a) {
  try {
    parse_pressure_wall_args(a);
  } catch (const ArgError& e) {
    return e.keyword();
  }
  return "<no error>";
}
const Args kMinimal = {"bottom", "b", "top", "t", "pressure", "100"};
Args with(Args extra) {
  Args a = kMinimal;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
}  // namespace

TEST(ParseNumber, WholeTokenOnly) {
  EXPECT_DOUBLE_EQ(friction::parse_number("k", "1e3"), 1000.0);
  EXPECT_DOUBLE_EQ(friction::parse_number("k", "-2.5"), -2.5);
  EXPECT_THROW(friction::parse_number("k", "1e3x"), ArgError);
  EXPECT_THROW(friction::parse_number("k", ""), ArgError);
  EXPECT_THROW(friction::parse_number("k", "nan"), ArgError);
  EXPECT_THROW(friction::parse_number("k", "inf"), ArgError);
  EXPECT_THROW(friction::parse_number("k", "1e999"), ArgError);
  EXPECT_EQ(friction::parse_integer("k", "42"), 42);
  EXPECT_THROW(friction::parse_integer("k", "4.2"), ArgError);
}

TEST(PressureWallArgs, MinimalAndDefaults) {
  const auto a = parse_pressure_wall_args(kMinimal);
  EXPECT_EQ(a.bottom_group, "b");
  EXPECT_EQ(a.top_group, "t");
  EXPECT_FALSE(a.pressure.is_variable);
  EXPECT_DOUBLE_EQ(a.pressure.value, 100.0);
  EXPECT_DOUBLE_EQ(a.vx.value, 0.0);
  EXPECT_EQ(a.shear, friction::ShearMode::Both);
  EXPECT_FALSE(a.mass.has_value());
  EXPECT_DOUBLE_EQ(a.zeta, 1.0);
}

TEST(PressureWallArgs, AllKeywords) {
  const auto a = parse_pressure_wall_args(with({"vx", "v_speed", "shear", "top", "mass", "2.5", "zeta", "0"}));
  EXPECT_TRUE(a.vx.is_variable);
  EXPECT_EQ(a.vx.variable, "speed");
  EXPECT_EQ(a.shear, friction::ShearMode::Top);
  EXPECT_DOUBLE_EQ(*a.mass, 2.5);
  EXPECT_DOUBLE_EQ(a.zeta, 0.0);
  const auto b = parse_pressure_wall_args({"pressure", "v_p", "top", "t", "bottom", "b"});
  EXPECT_TRUE(b.pressure.is_variable);
  EXPECT_EQ(b.pressure.variable, "p");
}

TEST(PressureWallArgs, ErrorsNameTheKeyword) {
  EXPECT_EQ(error_keyword({"top", "t", "pressure", "1"}), "bottom");
  EXPECT_EQ(error_keyword({"bottom", "b", "pressure", "1"}), "top");
  EXPECT_EQ(error_keyword({"bottom", "b", "top", "t"}), "pressure");
  EXPECT_EQ(error_keyword({"bottom", "b", "top", "b", "pressure", "1"}), "top");
  EXPECT_EQ(error_keyword({"bottom", "b", "top", "t", "pressure", "0"}), "pressure");
  EXPECT_EQ(error_keyword({"bottom", "b", "top", "t", "pressure", "-3"}), "pressure");
  EXPECT_EQ(error_keyword({"bottom", "b", "top", "t", "pressure", "abc"}), "pressure");
  EXPECT_EQ(error_keyword({"bottom", "b", "top", "t", "pressure"}), "pressure");
  EXPECT_EQ(error_keyword({"bottom"}), "bottom");
  EXPECT_EQ(error_keyword(with({"vx"})), "vx");
  EXPECT_EQ(error_keyword(with({"vx", "fast"})), "vx");
  EXPECT_EQ(error_keyword(with({"vx", "v_"})), "vx");
  EXPECT_EQ(error_keyword(with({"shear", "sideways"})), "shear");
  EXPECT_EQ(error_keyword(with({"mass", "0"})), "mass");
  EXPECT_EQ(error_keyword(with({"mass", "-1"})), "mass");
  EXPECT_EQ(error_keyword(with({"zeta", "-0.1"})), "zeta");
  EXPECT_EQ(error_keyword(with({"zeta"})), "zeta");
  EXPECT_EQ(error_keyword(with({"speed", "1"})), "speed");
}
