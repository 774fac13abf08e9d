// See contact_model_settings_liggghts.h. Compiled with src/liggghts/model_styles/
// on the include path: LIGGGHTS' headers include its generated style lists,
// which Debian does not install; those stubs list the models read here.
#include "fix_insert_stream.h"  // first: Debian's fix_insert_stream_predefined.h uses FixInsertStream undeclared

#include "contact_model_settings_liggghts.h"

#include <cstring>
#include <type_traits>
#include <typeinfo>

#include "contact_models.h"
#include "fix_wall_gran.h"
#include "fix_wall_gran_base.h"
#include "pair_gran_base.h"
#include "pair_gran_proxy.h"

#include "liggghts/ledger_models_liggghts.h"

namespace {

using namespace LIGGGHTS::ContactModels;
using LIGGGHTS::ContactModels::ContactModelBase;

// ---- reaching private members: an explicit instantiation may name them
// ([temp.explicit]/12); the friend function hands the member pointer out.
template <typename Tag, typename Tag::type M>
struct Expose {
  friend typename Tag::type member(Tag) { return M; }
};
#define FRICTION_EXPOSE(TAG, CLASS, TYPE, NAME)  \
  struct TAG {                                   \
    using type = TYPE CLASS::*;                  \
    friend type member(TAG);                     \
  };                                             \
  template struct Expose<TAG, &CLASS::NAME>;

FRICTION_EXPOSE(PairImpl, LAMMPS_NS::PairGranProxy, LIGGGHTS::PairStyles::IGranularPairStyle*, impl)
FRICTION_EXPOSE(WallImpl, LAMMPS_NS::FixWallGran, LIGGGHTS::Walls::IGranularWall*, impl)

// ---- each model's on/off settings (registerSettings in its header), and its
// back pointer to the contact model where it keeps one (a layout check)
using Hertz = NormalModel<HERTZ>;
using HertzStiffness = NormalModel<HERTZ_STIFFNESS>;
using Hooke = NormalModel<HOOKE>;
using HookeStiffness = NormalModel<HOOKE_STIFFNESS>;
using HookeHysteresis = NormalModel<HOOKE_HYSTERESIS>;  // a NormalModel<HOOKE> with deltaMax in the history
using History = TangentialModel<TANGENTIAL_HISTORY>;
using NoHistory = TangentialModel<TANGENTIAL_NO_HISTORY>;
using Surface = SurfaceModel<SURFACE_DEFAULT>;
using Sjkr = CohesionModel<COHESION_SJKR>;
using Sjkr2 = CohesionModel<COHESION_SJKR2>;
using Cdt = RollingModel<ROLLING_CDT>;
using Epsd2 = RollingModel<ROLLING_EPSD2>;
using Epsd = RollingModel<ROLLING_EPSD>;
using Epsd3 = RollingModel<ROLLING_EPSD3>;

FRICTION_EXPOSE(HertzDamp, Hertz, bool, tangential_damping)
FRICTION_EXPOSE(HertzLimit, Hertz, bool, limitForce)
FRICTION_EXPOSE(HertzHeat, Hertz, bool, heating)
FRICTION_EXPOSE(HertzHeatTrack, Hertz, bool, heating_track)
FRICTION_EXPOSE(HertzElastic, Hertz, bool, elasticpotflag_)
FRICTION_EXPOSE(HertzDissipated, Hertz, bool, dissipatedflag_)
FRICTION_EXPOSE(HertzBonded, Hertz, bool, disable_when_bonded_)
FRICTION_EXPOSE(HertzBack, Hertz, ContactModelBase*, cmb)
FRICTION_EXPOSE(HertzStiffDamp, HertzStiffness, bool, tangential_damping)
FRICTION_EXPOSE(HertzStiffLimit, HertzStiffness, bool, limitForce)
FRICTION_EXPOSE(HookeViscous, Hooke, bool, viscous)
FRICTION_EXPOSE(HookeDamp, Hooke, bool, tangential_damping)
FRICTION_EXPOSE(HookeLimit, Hooke, bool, limitForce)
FRICTION_EXPOSE(HookeKtToKn, Hooke, bool, ktToKn)
FRICTION_EXPOSE(HookeHeat, Hooke, bool, heating)
FRICTION_EXPOSE(HookeHeatTrack, Hooke, bool, heating_track)
FRICTION_EXPOSE(HookeElastic, Hooke, bool, elasticpotflag_)
FRICTION_EXPOSE(HookeDissipated, Hooke, bool, dissipatedflag_)
FRICTION_EXPOSE(HookeBonded, Hooke, bool, disable_when_bonded_)
FRICTION_EXPOSE(HookeBack, Hooke, ContactModelBase*, cmb)
FRICTION_EXPOSE(HookeStiffDamp, HookeStiffness, bool, tangential_damping)
FRICTION_EXPOSE(HookeStiffAbsolute, HookeStiffness, bool, absolute_damping)
FRICTION_EXPOSE(HookeStiffLimit, HookeStiffness, bool, limitForce)
FRICTION_EXPOSE(HookeStiffElastic, HookeStiffness, bool, elasticpotflag_)
FRICTION_EXPOSE(HookeStiffDissipated, HookeStiffness, bool, dissipatedflag_)
FRICTION_EXPOSE(HistoryHeat, History, bool, heating)
FRICTION_EXPOSE(HistoryHeatTrack, History, bool, heating_track)
FRICTION_EXPOSE(HistoryElastic, History, bool, elasticpotflag_)
FRICTION_EXPOSE(HistoryDissipated, History, bool, dissipatedflag_)
FRICTION_EXPOSE(HistoryBack, History, ContactModelBase*, cmb)
FRICTION_EXPOSE(HistoryOffset, History, int, history_offset)
FRICTION_EXPOSE(HysteresisOffset, HookeHysteresis, int, history_offset)
FRICTION_EXPOSE(NoHistoryBonded, NoHistory, bool, disable_when_bonded_)
FRICTION_EXPOSE(NoHistoryDissipated, NoHistory, bool, dissipatedflag_)
FRICTION_EXPOSE(SjkrReduce, Sjkr, bool, tangentialReduce_)
FRICTION_EXPOSE(Sjkr2Reduce, Sjkr2, bool, tangentialReduce_)
FRICTION_EXPOSE(CdtTorsion, Cdt, bool, torsion_torque)
FRICTION_EXPOSE(Epsd2Torsion, Epsd2, bool, torsion_torque)
FRICTION_EXPOSE(Epsd2HistoryOffset, Epsd2, int, history_offset)
FRICTION_EXPOSE(EpsdTorsion, Epsd, bool, torsion_torque)
FRICTION_EXPOSE(EpsdHistoryOffset, Epsd, int, history_offset)
FRICTION_EXPOSE(Epsd3Torsion, Epsd3, bool, torsion_torque)
FRICTION_EXPOSE(Epsd3HistoryOffset, Epsd3, int, history_offset)
FRICTION_EXPOSE(SurfaceElastic, Surface, bool, elasticpotflag_)
FRICTION_EXPOSE(SurfaceDissipated, Surface, bool, dissipatedflag_)

using Out = friction_liggghts::ContactModelSettings;

// One on/off setting of a model: its LIGGGHTS keyword and its member.
template <class Model>
struct Setting {
  const char* keyword;
  bool Model::*member;
};

// The model's settings into o; false (o.problem set) if a value does not
// read as a bool where the headers put it, or the model's pointer to its
// contact model (where it keeps one) is not `cm` (LIGGGHTS laid out otherwise).
template <class Model, std::size_t N>
bool read_settings(const Model& m, const Setting<Model> (&list)[N], ContactModelBase* Model::*back,
                   const ContactModelBase* cm, const char* model, Out& o) {
  if (back && m.*back != cm) {
    o.problem = std::string("the ") + model + " model's pointer to its contact model is not where the headers put it";
    return false;
  }
  for (const Setting<Model>& s : list) {
    unsigned char byte;
    std::memcpy(&byte, &(m.*(s.member)), 1);
    if (byte > 1) {
      o.problem = std::string("setting '") + s.keyword + "' does not read as a bool (LIGGGHTS laid out otherwise)";
      return false;
    }
    o.settings.emplace_back(s.keyword, byte == 1);
  }
  return true;
}

// (computeElasticPotential and computeDissipatedEnergy are keywords of several
// models: one setting, which LIGGGHTS propagates to every model that registers it)
bool settings_of(const Hertz& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Hertz> list[] = {
      {"tangential_damping", member(HertzDamp{})},        {"limitForce", member(HertzLimit{})},
      {"heating_normal_hertz", member(HertzHeat{})},      {"heating_tracking", member(HertzHeatTrack{})},
      {"computeElasticPotential", member(HertzElastic{})}, {"computeDissipatedEnergy", member(HertzDissipated{})},
      {"disableNormalWhenBonded", member(HertzBonded{})}};
  return read_settings(m, list, member(HertzBack{}), cm, "normal", o);
}
bool settings_of(const HertzStiffness& m, const ContactModelBase* cm, Out& o) {
  static const Setting<HertzStiffness> list[] = {{"tangential_damping", member(HertzStiffDamp{})},
                                                 {"limitForce", member(HertzStiffLimit{})}};
  return read_settings(m, list, static_cast<ContactModelBase* HertzStiffness::*>(nullptr), cm, "normal", o);
}
bool settings_of(const Hooke& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Hooke> list[] = {
      {"viscous", member(HookeViscous{})},                {"tangential_damping", member(HookeDamp{})},
      {"limitForce", member(HookeLimit{})},               {"ktToKnUser", member(HookeKtToKn{})},
      {"heating_normal_hooke", member(HookeHeat{})},      {"heating_tracking", member(HookeHeatTrack{})},
      {"computeElasticPotential", member(HookeElastic{})}, {"computeDissipatedEnergy", member(HookeDissipated{})},
      {"disableNormalWhenBonded", member(HookeBonded{})}};
  return read_settings(m, list, member(HookeBack{}), cm, "normal", o);
}
bool settings_of(const HookeStiffness& m, const ContactModelBase* cm, Out& o) {
  static const Setting<HookeStiffness> list[] = {
      {"tangential_damping", member(HookeStiffDamp{})}, {"absolute_damping", member(HookeStiffAbsolute{})},
      {"limitForce", member(HookeStiffLimit{})},        {"computeElasticPotential", member(HookeStiffElastic{})},
      {"computeDissipatedEnergy", member(HookeStiffDissipated{})}};
  return read_settings(m, list, static_cast<ContactModelBase* HookeStiffness::*>(nullptr), cm, "normal", o);
}
// hooke/hysteresis registers hooke's settings (its header uses viscous and
// tangential_damping; it has no limitForce, whatever the keyword says)
bool settings_of(const HookeHysteresis& m, const ContactModelBase* cm, Out& o) {
  if (!settings_of(static_cast<const Hooke&>(m), cm, o)) return false;
  o.normal_history_offset = m.*member(HysteresisOffset{});  // where it keeps deltaMax
  return true;
}
bool settings_of(const History& m, const ContactModelBase* cm, Out& o) {
  static const Setting<History> list[] = {
      {"heating_tangential_history", member(HistoryHeat{})}, {"heating_tracking", member(HistoryHeatTrack{})},
      {"computeElasticPotential", member(HistoryElastic{})}, {"computeDissipatedEnergy", member(HistoryDissipated{})}};
  if (!read_settings(m, list, member(HistoryBack{}), cm, "tangential", o)) return false;
  o.shear_history_offset = m.*member(HistoryOffset{});  // where it keeps the shear
  return true;
}
bool settings_of(const NoHistory& m, const ContactModelBase* cm, Out& o) {
  static const Setting<NoHistory> list[] = {{"disableTangentialWhenBonded", member(NoHistoryBonded{})},
                                            {"computeDissipatedEnergy", member(NoHistoryDissipated{})}};
  return read_settings(m, list, static_cast<ContactModelBase* NoHistory::*>(nullptr), cm, "tangential", o);
}
bool settings_of(const Surface& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Surface> list[] = {{"computeElasticPotential", member(SurfaceElastic{})},
                                          {"computeDissipatedEnergy", member(SurfaceDissipated{})}};
  return read_settings(m, list, static_cast<ContactModelBase* Surface::*>(nullptr), cm, "surface", o);
}
bool settings_of(const Sjkr& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Sjkr> list[] = {{"tangential_reduce", member(SjkrReduce{})}};
  return read_settings(m, list, static_cast<ContactModelBase* Sjkr::*>(nullptr), cm, "cohesion", o);
}
bool settings_of(const Sjkr2& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Sjkr2> list[] = {{"tangential_reduce", member(Sjkr2Reduce{})}};
  return read_settings(m, list, static_cast<ContactModelBase* Sjkr2::*>(nullptr), cm, "cohesion", o);
}
bool settings_of(const Cdt& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Cdt> list[] = {{"torsionTorque", member(CdtTorsion{})}};
  return read_settings(m, list, static_cast<ContactModelBase* Cdt::*>(nullptr), cm, "rolling", o);
}
bool settings_of(const Epsd2& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Epsd2> list[] = {{"torsionTorque", member(Epsd2Torsion{})}};
  if (!read_settings(m, list, static_cast<ContactModelBase* Epsd2::*>(nullptr), cm, "rolling", o)) return false;
  o.rolling_history_offset = m.*member(Epsd2HistoryOffset{});  // where it keeps its stored torque
  return true;
}
bool settings_of(const Epsd& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Epsd> list[] = {{"torsionTorque", member(EpsdTorsion{})}};
  if (!read_settings(m, list, static_cast<ContactModelBase* Epsd::*>(nullptr), cm, "rolling", o)) return false;
  o.rolling_history_offset = m.*member(EpsdHistoryOffset{});
  return true;
}
bool settings_of(const Epsd3& m, const ContactModelBase* cm, Out& o) {
  static const Setting<Epsd3> list[] = {{"torsionTorque", member(Epsd3Torsion{})}};
  if (!read_settings(m, list, static_cast<ContactModelBase* Epsd3::*>(nullptr), cm, "rolling", o)) return false;
  o.rolling_history_offset = m.*member(Epsd3HistoryOffset{});
  return true;
}

// The ledger's wrappers (ledger_models_liggghts.h) are read as the stock
// models they derive from and call.
template <class Model>
struct WrapperOf {
  using type = void;
};
template <>
struct WrapperOf<HertzStiffness> {
  using type = NormalModel<friction_liggghts::kLedgerHertzStiffness>;
};
template <>
struct WrapperOf<Hertz> {
  using type = NormalModel<friction_liggghts::kLedgerHertz>;
};
template <>
struct WrapperOf<History> {
  using type = TangentialModel<friction_liggghts::kLedgerHistory>;
};

// A model given by its base class: the settings of the model it is (by its
// dynamic type, or the stock model a ledger wrapper derives from), false
// (o.problem set) if it is none of `Models`.
template <class... Models, class Base>
bool settings_of_any(const Base* m, const ContactModelBase* cm, const char* kind, Out& o) {
  bool read = false, found = false;
  auto try_one = [&](auto* tag) {
    using Model = std::remove_pointer_t<decltype(tag)>;
    if (found || !m || (typeid(*m) != typeid(Model) && typeid(*m) != typeid(typename WrapperOf<Model>::type))) return;
    found = true;
    read = settings_of(static_cast<const Model&>(*m), cm, o);
  };
  (try_one(static_cast<Models*>(nullptr)), ...);
  if (!found) o.problem = std::string("its ") + kind + " model is none whose settings compute dissipation reads";
  return found && read;
}

// A keyword registered by several models is one setting: keep its first value
// (the engine's Settings propagates one value to every target).
void unique(Out& o) {
  std::vector<std::pair<std::string, bool>> kept;
  for (const auto& s : o.settings) {
    bool seen = false;
    for (const auto& k : kept) seen = seen || k.first == s.first;
    if (!seen) kept.push_back(s);
  }
  o.settings = kept;
}

// ---- the contact model inside a pair style's or a wall's implementation:
// either one of LIGGGHTS' whitelisted laws (a ContactModel<GranStyle<...>>
// holding its models as members), or, for a combination Debian's build did
// not whitelist (e.g. hertz + history + epsd2), the generic
// ContactModel<GranStyle<>>, which holds them through base-class pointers.
template <int M, int T, int C, int R>
struct Law {
  using CM = ContactModel<GranStyle<M, T, C, R, SURFACE_DEFAULT>>;
  using Pair = LIGGGHTS::PairStyles::Granular<CM>;
  using Wall = LIGGGHTS::Walls::Granular<CM>;
};

#define FRICTION_LAW(N, M, T, C, R)                                                            \
  using Law_##N = Law<M, T, C, R>;                                                             \
  FRICTION_EXPOSE(PairModel_##N, Law_##N::Pair, Law_##N::CM, cmodel)                           \
  FRICTION_EXPOSE(WallModel_##N, Law_##N::Wall, Law_##N::CM, cmodel)                           \
  FRICTION_EXPOSE(Normal_##N, Law_##N::CM, NormalModel<M>, normalModel)                        \
  FRICTION_EXPOSE(Tangential_##N, Law_##N::CM, TangentialModel<T>, tangentialModel)            \
  FRICTION_EXPOSE(Surface_##N, Law_##N::CM, Surface, surfaceModel)                             \
  FRICTION_EXPOSE(Cohesion_##N, Law_##N::CM, CohesionModel<C>, cohesionModel)                 \
  FRICTION_EXPOSE(Rolling_##N, Law_##N::CM, RollingModel<R>, rollingModel)

// every normal x tangential model read, with each cohesion (no cohesion X, sjkr S, sjkr2 Z) and rolling
// model (none O, cdt C, epsd2 E, epsd D, epsd3 F)
#define FRICTION_LAWS_WITH(N, M, T, CN, COH)        \
  FRICTION_LAW(N##CN##O, M, T, COH, ROLLING_OFF)   \
  FRICTION_LAW(N##CN##C, M, T, COH, ROLLING_CDT)   \
  FRICTION_LAW(N##CN##E, M, T, COH, ROLLING_EPSD2) \
  FRICTION_LAW(N##CN##D, M, T, COH, ROLLING_EPSD)  \
  FRICTION_LAW(N##CN##F, M, T, COH, ROLLING_EPSD3)
#define FRICTION_LAWS_OF(N, M, T)                 \
  FRICTION_LAWS_WITH(N, M, T, X, COHESION_OFF)   \
  FRICTION_LAWS_WITH(N, M, T, S, COHESION_SJKR)  \
  FRICTION_LAWS_WITH(N, M, T, Z, COHESION_SJKR2)
FRICTION_LAWS_OF(HzH, HERTZ, TANGENTIAL_HISTORY)
FRICTION_LAWS_OF(HzN, HERTZ, TANGENTIAL_NO_HISTORY)
FRICTION_LAWS_OF(HsH, HERTZ_STIFFNESS, TANGENTIAL_HISTORY)
FRICTION_LAWS_OF(HsN, HERTZ_STIFFNESS, TANGENTIAL_NO_HISTORY)
FRICTION_LAWS_OF(HkH, HOOKE, TANGENTIAL_HISTORY)
FRICTION_LAWS_OF(HkN, HOOKE, TANGENTIAL_NO_HISTORY)
FRICTION_LAWS_OF(KsH, HOOKE_STIFFNESS, TANGENTIAL_HISTORY)
FRICTION_LAWS_OF(KsN, HOOKE_STIFFNESS, TANGENTIAL_NO_HISTORY)
FRICTION_LAWS_OF(HyH, HOOKE_HYSTERESIS, TANGENTIAL_HISTORY)
FRICTION_LAWS_OF(HyN, HOOKE_HYSTERESIS, TANGENTIAL_NO_HISTORY)

// the ledger's contact models: pair styles only (walls keep the stock models)
#define FRICTION_LEDGER_LAW(N, CMT, M)                                                                     \
  using LedgerPair_##N = LIGGGHTS::PairStyles::Granular<CMT>;                                              \
  FRICTION_EXPOSE(LedgerPairModel_##N, LedgerPair_##N, CMT, cmodel)                                        \
  FRICTION_EXPOSE(LedgerNormal_##N, CMT::Ids, NormalModel<M>, normalModel)                                 \
  FRICTION_EXPOSE(LedgerTangential_##N, CMT::Ids, TangentialModel<friction_liggghts::kLedgerHistory>, tangentialModel) \
  FRICTION_EXPOSE(LedgerSurface_##N, CMT::Ids, Surface, surfaceModel)                                      \
  FRICTION_EXPOSE(LedgerCohesion_##N, CMT::Ids, CohesionModel<COHESION_OFF>, cohesionModel)                \
  FRICTION_EXPOSE(LedgerRolling_##N, CMT::Ids, RollingModel<ROLLING_OFF>, rollingModel)
FRICTION_LEDGER_LAW(Hs, friction_liggghts::LedgerHertzStiffnessModel, friction_liggghts::kLedgerHertzStiffness)
FRICTION_LEDGER_LAW(Hz, friction_liggghts::LedgerHertzModel, friction_liggghts::kLedgerHertz)

using Generic = ContactModel<GranStyle<>>;
FRICTION_EXPOSE(GenericPairModel, LIGGGHTS::PairStyles::Granular<Generic>, Generic, cmodel)
FRICTION_EXPOSE(GenericWallModel, LIGGGHTS::Walls::Granular<Generic>, Generic, cmodel)
FRICTION_EXPOSE(GenericNormal, Generic, NormalModelBase*, normalModel)
FRICTION_EXPOSE(GenericTangential, Generic, TangentialModelBase*, tangentialModel)
FRICTION_EXPOSE(GenericCohesion, Generic, CohesionModelBase*, cohesionModel)
FRICTION_EXPOSE(GenericSurface, Generic, SurfaceModelBase*, surfaceModel)
FRICTION_EXPOSE(GenericRolling, Generic, RollingModelBase*, rollingModel)

// The settings of a contact model's five models, if `is_wall` is what the
// model says of itself.
Out settings_of_models(const ContactModelBase& cm, bool is_wall, const NormalModelBase* normal,
                       const TangentialModelBase* tangential, const CohesionModelBase* cohesion,
                       const SurfaceModelBase* surface, const RollingModelBase* rolling) {
  Out o;
  if (const_cast<ContactModelBase&>(cm).is_wall() != is_wall) {
    o.problem = "the contact model's wall flag is not where the headers put it";
    return o;
  }
  const ContactModelBase* base = &cm;
  const bool rolling_read =
      rolling && typeid(*rolling) == typeid(RollingModel<ROLLING_OFF>) ? true
                                                                        : settings_of_any<Cdt, Epsd2, Epsd, Epsd3>(rolling, base, "rolling", o);
  const bool cohesion_read =
      cohesion && typeid(*cohesion) == typeid(CohesionModel<COHESION_OFF>) ? true
                                                                           : settings_of_any<Sjkr, Sjkr2>(cohesion, base, "cohesion", o);
  if (!(cohesion_read && settings_of_any<Hertz, HertzStiffness, Hooke, HookeStiffness, HookeHysteresis>(normal, base, "normal", o) &&
        settings_of_any<History, NoHistory>(tangential, base, "tangential", o) &&
        settings_of_any<Surface>(surface, base, "surface", o) && rolling_read))
    o.settings.clear();
  unique(o);
  return o;
}

template <class CM, class NormalTag, class TangentialTag, class CohesionTag, class SurfaceTag, class RollingTag>
Out settings_of_model(CM& cm, bool is_wall) {
  return settings_of_models(cm, is_wall, &(cm.*member(NormalTag{})), &(cm.*member(TangentialTag{})),
                            &(cm.*member(CohesionTag{})), &(cm.*member(SurfaceTag{})), &(cm.*member(RollingTag{})));
}
Out settings_of_generic(Generic& cm, bool is_wall) {
  return settings_of_models(cm, is_wall, cm.*member(GenericNormal{}), cm.*member(GenericTangential{}),
                            cm.*member(GenericCohesion{}), cm.*member(GenericSurface{}), cm.*member(GenericRolling{}));
}

// The implementation `impl` (of a pair style or a wall) if it is the law's, by its type's name.
template <class Impl, class Object>
Object* as_law(Impl* impl) {
  return impl && std::strcmp(typeid(*impl).name(), typeid(Object).name()) == 0 ? static_cast<Object*>(impl)
                                                                                : nullptr;
}

#define FRICTION_TRY_PAIR(N)                                                                                  \
  if (auto* p = as_law<LIGGGHTS::PairStyles::IGranularPairStyle, Law_##N::Pair>(impl))                      \
    return settings_of_model<Law_##N::CM, Normal_##N, Tangential_##N, Cohesion_##N, Surface_##N, Rolling_##N>( \
        p->*member(PairModel_##N{}), false);
#define FRICTION_TRY_WALL(N)                                                                                  \
  if (auto* w = as_law<LIGGGHTS::Walls::IGranularWall, Law_##N::Wall>(impl))                                \
    return settings_of_model<Law_##N::CM, Normal_##N, Tangential_##N, Cohesion_##N, Surface_##N, Rolling_##N>( \
        w->*member(WallModel_##N{}), true);
#define FRICTION_TRY_WITH(TRY, N) TRY(N##O) TRY(N##C) TRY(N##E) TRY(N##D) TRY(N##F)
#define FRICTION_TRY_ALL(TRY, N) FRICTION_TRY_WITH(TRY, N##X) FRICTION_TRY_WITH(TRY, N##S) FRICTION_TRY_WITH(TRY, N##Z)
#define FRICTION_TRY_EVERY(TRY)                                                                              \
  FRICTION_TRY_ALL(TRY, HzH) FRICTION_TRY_ALL(TRY, HzN) FRICTION_TRY_ALL(TRY, HsH) FRICTION_TRY_ALL(TRY, HsN) \
  FRICTION_TRY_ALL(TRY, HkH) FRICTION_TRY_ALL(TRY, HkN) FRICTION_TRY_ALL(TRY, KsH) FRICTION_TRY_ALL(TRY, KsN) \
  FRICTION_TRY_ALL(TRY, HyH) FRICTION_TRY_ALL(TRY, HyN)

}  // namespace

namespace friction_liggghts {

ContactModelSettings read_model_settings(LAMMPS_NS::PairGran* pair) {
  auto* proxy = dynamic_cast<LAMMPS_NS::PairGranProxy*>(pair);
  ContactModelSettings none;
  if (!proxy) {
    none.problem = "the pair style is not LIGGGHTS 3.8's pair_style gran";
    return none;
  }
  LIGGGHTS::PairStyles::IGranularPairStyle* impl = proxy->*member(PairImpl{});
#define FRICTION_TRY_LEDGER(N, CMT)                                                                              \
  if (auto* p = as_law<LIGGGHTS::PairStyles::IGranularPairStyle, LedgerPair_##N>(impl))                        \
    return settings_of_model<CMT, LedgerNormal_##N, LedgerTangential_##N, LedgerCohesion_##N, LedgerSurface_##N, \
                             LedgerRolling_##N>(p->*member(LedgerPairModel_##N{}), false);
  FRICTION_TRY_LEDGER(Hs, friction_liggghts::LedgerHertzStiffnessModel)
  FRICTION_TRY_LEDGER(Hz, friction_liggghts::LedgerHertzModel)
  FRICTION_TRY_EVERY(FRICTION_TRY_PAIR)
  if (auto* p = as_law<LIGGGHTS::PairStyles::IGranularPairStyle, LIGGGHTS::PairStyles::Granular<Generic>>(impl))
    return settings_of_generic(p->*member(GenericPairModel{}), false);
  none.problem = "its contact model is none of the laws whose settings compute dissipation reads";
  return none;
}

ContactModelSettings read_model_settings(LAMMPS_NS::FixWallGran* wall) {
  LIGGGHTS::Walls::IGranularWall* impl = wall->*member(WallImpl{});
  FRICTION_TRY_EVERY(FRICTION_TRY_WALL)
  if (auto* w = as_law<LIGGGHTS::Walls::IGranularWall, LIGGGHTS::Walls::Granular<Generic>>(impl))
    return settings_of_generic(w->*member(GenericWallModel{}), true);
  ContactModelSettings none;
  none.problem = "its contact model is none of the laws whose settings compute dissipation reads";
  return none;
}

}  // namespace friction_liggghts
