#include "output_layout.h"

#include <algorithm>

#include "arg_error.h"

namespace friction {

namespace {

std::string canonical(const std::string& key) {
  const std::string suffix = ":std";
  if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
    return key.substr(0, key.size() - suffix.size()) + "_std";
  return key;
}

// The entries of dissipation_columns.def in file order.
struct DefEntry {
  bool sample;
  int id;
};
constexpr DefEntry kFileOrder[] = {
#define DISS_SAMPLE(id, key, unit, doc) {true, diss::id},
#define DISS_EXTRA(id, key, unit, doc) {false, diss::id},
#include "dissipation_columns.def"
#undef DISS_SAMPLE
#undef DISS_EXTRA
};
static_assert(diss::kNumSample >= kLayout1Samples && diss::kNumExtra >= kLayout1Extras,
              "dissipation_columns.def: layout 1's entries are never removed");

diss::VectorLayout build_vector_layout() {
  using namespace diss;
  std::vector<std::string> keys;
  int mean_at[kNumSample], std_at[kNumSample], extra_at[kNumExtra];
  auto add = [&](const std::string& key) {
    keys.push_back(key);
    return static_cast<int>(keys.size()) - 1;
  };
  for (int k = 0; k < kLayout1Samples; ++k) mean_at[k] = add(kSampleInfo[k].key);
  for (int k = 0; k < kLayout1Samples; ++k) std_at[k] = add(std::string(kSampleInfo[k].key) + "_std");
  for (int k = 0; k < kLayout1Extras; ++k) extra_at[k] = add(kExtraInfo[k].key);
  for (const DefEntry& e : kFileOrder) {  // entries after layout 1, in file order
    if (e.sample && e.id >= kLayout1Samples && e.id < kNumSample) {
      mean_at[e.id] = add(kSampleInfo[e.id].key);
      std_at[e.id] = add(std::string(kSampleInfo[e.id].key) + "_std");
    } else if (!e.sample && e.id >= kLayout1Extras && e.id < kNumExtra) {
      extra_at[e.id] = add(kExtraInfo[e.id].key);
    }
  }
  VectorLayout v{OutputLayout(keys), {}, {}, {}};
  std::copy(mean_at, mean_at + kNumSample, v.mean_at);
  std::copy(std_at, std_at + kNumSample, v.std_at);
  std::copy(extra_at, extra_at + kNumExtra, v.extra_at);
  return v;
}

template <std::size_t N>
std::vector<std::string> keys_of(const ColumnInfo (&info)[N]) {
  std::vector<std::string> keys;
  for (const ColumnInfo& c : info) keys.push_back(c.key);
  return keys;
}

}  // namespace

int OutputLayout::find(const std::string& key) const {
  const std::string k = canonical(key);
  const auto it = std::find(keys_.begin(), keys_.end(), k);
  return it == keys_.end() ? -1 : static_cast<int>(it - keys_.begin());
}

std::vector<int> OutputLayout::select(const std::vector<std::string>& keys, const std::string& keyword) const {
  if (keys.empty()) throw ArgError(keyword, "expects at least one key");
  std::vector<int> out;
  for (const std::string& key : keys) {
    const int at = find(key);
    if (at < 0)
      throw ArgError(keyword, "unknown key '" + key + "' (the keys are listed in the style's docs page; a "
                              "standard deviation is KEY:std or KEY_std)");
    if (std::find(out.begin(), out.end(), at) != out.end())
      throw ArgError(keyword, "key '" + key + "' is listed twice");
    out.push_back(at);
  }
  return out;
}

std::vector<std::string> OutputLayout::keys_after(const std::vector<std::string>& args, std::size_t i,
                                                 bool (*is_keyword)(const std::string&)) const {
  std::vector<std::string> keys;
  for (std::size_t k = i + 1; k < args.size() && !(is_keyword(args[k]) && find(args[k]) < 0); ++k)
    keys.push_back(args[k]);
  try {
    select(keys, args[i]);
  } catch (const ArgError& e) {
    throw ArgError(args[i], std::string(e.what()).substr(std::string("keyword '").size() + args[i].size() + 3) +
                                "; the keys run to the next keyword");
  }
  return keys;
}

std::string OutputLayout::map_text(const std::string& prefix, const std::vector<int>& positions, int width) const {
  std::string text, line;
  const int n = positions.empty() ? size() : static_cast<int>(positions.size());
  for (int k = 0; k < n; ++k) {
    const int at = positions.empty() ? k : positions[k];
    std::string item = prefix + "[" + std::to_string(k + 1) + "] " + keys_[at] + (k + 1 < n ? "," : "");
    if (!line.empty() && static_cast<int>(line.size() + 1 + item.size()) > width) {
      text += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "  " : " ") + item;
  }
  return text + line + "\n";
}

namespace diss {
const VectorLayout& vector_layout() {
  static const VectorLayout layout = build_vector_layout();
  return layout;
}
std::vector<std::string> sample_keys() { return keys_of(kSampleInfo); }
}  // namespace diss

const OutputLayout& profile_layout() {
  static_assert(profile::kNumColumns >= kLayout1ProfileColumns, "profile_columns.def: columns are never removed");
  static const OutputLayout layout(keys_of(profile::kInfo));
  return layout;
}

const OutputLayout& pressure_wall_layout() {
  static_assert(wall::kNumColumns >= kLayout1WallColumns, "pressure_wall_columns.def: columns are never removed");
  static const OutputLayout layout(keys_of(wall::kInfo));
  return layout;
}

}  // namespace friction
