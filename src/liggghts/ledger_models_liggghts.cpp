// The ledger's wrapper contact models (ledger_models_liggghts.h) and their
// registration in LIGGGHTS 3.8's pair style factory under the stock styles'
// hash codes. Compiled against LIGGGHTS' contact model headers, with the
// style lists cmake/FindLIGGGHTS.cmake generates from the installed headers.
#include "fix_insert_stream.h"  // first: Debian's fix_insert_stream_predefined.h uses FixInsertStream undeclared

#include <map>
#include <string>
#include <typeinfo>
#include <utility>

#include "settings.h"  // before pair_gran_base.h, which uses it undeclared
#include "granular_pair_style.h"
#include "pair_gran_base.h"
#include "pair_gran_proxy.h"

#include "liggghts/ledger_models_liggghts.h"

namespace friction_liggghts {

LedgerState g_ledger;

// the private members the wrappers read
template struct LedgerExpose<LedgerHistoryOffset, &LIGGGHTS::ContactModels::TangentialModel<
                                                       LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>::history_offset>;
template struct LedgerExpose<LedgerCoeffFrict, &LIGGGHTS::ContactModels::TangentialModel<
                                                   LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>::coeffFrict>;

namespace {

using PairFactoryBase = LIGGGHTS::Utils::AbstractFactory<LIGGGHTS::PairStyles::IGranularPairStyle>;
using PairCreator = LIGGGHTS::PairStyles::IGranularPairStyle* (*)(LAMMPS_NS::LAMMPS*, LAMMPS_NS::PairGran*, int64_t);
using StyleTable = std::map<std::pair<std::string, int>, PairCreator>;
}  // namespace

// The factory's table: addStyle() would replace the built-in entry too, but
// prints "WARNING! Style collision detected!" on every run; the table is
// private, reached the same way as the models' members.
struct StyleTableTag {
  using type = StyleTable PairFactoryBase::*;
  friend type member(StyleTableTag);
};
struct PairImplTag {
  using type = LIGGGHTS::PairStyles::IGranularPairStyle* LAMMPS_NS::PairGranProxy::*;
  friend type member(PairImplTag);
};
template struct LedgerExpose<StyleTableTag, &PairFactoryBase::styleTable>;
template struct LedgerExpose<PairImplTag, &LAMMPS_NS::PairGranProxy::impl>;

namespace {
template <class CM>
LIGGGHTS::PairStyles::IGranularPairStyle* make_pair(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::PairGran* parent, int64_t hash) {
  return new LIGGGHTS::PairStyles::Granular<CM>(lmp, parent, hash);
}
}  // namespace

void register_ledger_models() {
  static bool done = false;
  if (done) return;
  done = true;
  StyleTable& table = LIGGGHTS::PairStyles::Factory::instance().*member(StyleTableTag{});
  table[{"gran", static_cast<int>(StockHertzStiffnessHistory::HASHCODE)}] = &make_pair<LedgerHertzStiffnessModel>;
  table[{"gran", static_cast<int>(StockHertzHistory::HASHCODE)}] = &make_pair<LedgerHertzModel>;
}

const char* ledger_models_text() {
  return "pair_style gran model hertz/stiffness | hertz, tangential history, no cohesion, no rolling_friction, "
         "surface default";
}

bool pair_has_ledger(LAMMPS_NS::PairGran* pair) {
  auto* proxy = dynamic_cast<LAMMPS_NS::PairGranProxy*>(pair);
  if (!proxy) return false;
  LIGGGHTS::PairStyles::IGranularPairStyle* impl = proxy->*member(PairImplTag{});
  if (!impl) return false;
  const std::type_info& t = typeid(*impl);
  return t == typeid(LIGGGHTS::PairStyles::Granular<LedgerHertzStiffnessModel>) ||
         t == typeid(LIGGGHTS::PairStyles::Granular<LedgerHertzModel>);
}

}  // namespace friction_liggghts
