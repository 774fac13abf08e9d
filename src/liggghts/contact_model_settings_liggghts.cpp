// See contact_model_settings_liggghts.h. Compiled with src/liggghts/model_styles/
// on the include path: LIGGGHTS' headers include its generated style lists,
// which Debian does not install; those stubs list the models read here.
#include "fix_insert_stream.h"  // first: Debian's fix_insert_stream_predefined.h uses FixInsertStream undeclared

#include "contact_model_settings_liggghts.h"

#include <cstring>
#include <typeinfo>

#include "contact_models.h"
#include "fix_wall_gran.h"
#include "fix_wall_gran_base.h"
#include "pair_gran_base.h"
#include "pair_gran_proxy.h"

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
using History = TangentialModel<TANGENTIAL_HISTORY>;
using NoHistory = TangentialModel<TANGENTIAL_NO_HISTORY>;
using Surface = SurfaceModel<SURFACE_DEFAULT>;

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
FRICTION_EXPOSE(NoHistoryBonded, NoHistory, bool, disable_when_bonded_)
FRICTION_EXPOSE(NoHistoryDissipated, NoHistory, bool, dissipatedflag_)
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
bool settings_of(const History& m, const ContactModelBase* cm, Out& o) {
  static const Setting<History> list[] = {
      {"heating_tangential_history", member(HistoryHeat{})}, {"heating_tracking", member(HistoryHeatTrack{})},
      {"computeElasticPotential", member(HistoryElastic{})}, {"computeDissipatedEnergy", member(HistoryDissipated{})}};
  return read_settings(m, list, member(HistoryBack{}), cm, "tangential", o);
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

// ---- one supported law: its contact model inside a pair style's or a wall's implementation
template <int M, int T>
struct Law {
  using CM = ContactModel<GranStyle<M, T, COHESION_OFF, ROLLING_OFF, SURFACE_DEFAULT>>;
  using Pair = LIGGGHTS::PairStyles::Granular<CM>;
  using Wall = LIGGGHTS::Walls::Granular<CM>;
};

#define FRICTION_LAW(N, M, T)                                                                  \
  using Law_##N = Law<M, T>;                                                                   \
  FRICTION_EXPOSE(PairModel_##N, Law_##N::Pair, Law_##N::CM, cmodel)                           \
  FRICTION_EXPOSE(WallModel_##N, Law_##N::Wall, Law_##N::CM, cmodel)                           \
  FRICTION_EXPOSE(Normal_##N, Law_##N::CM, NormalModel<M>, normalModel)                        \
  FRICTION_EXPOSE(Tangential_##N, Law_##N::CM, TangentialModel<T>, tangentialModel)            \
  FRICTION_EXPOSE(Surface_##N, Law_##N::CM, Surface, surfaceModel)

FRICTION_LAW(HzH, HERTZ, TANGENTIAL_HISTORY)
FRICTION_LAW(HzN, HERTZ, TANGENTIAL_NO_HISTORY)
FRICTION_LAW(HsH, HERTZ_STIFFNESS, TANGENTIAL_HISTORY)
FRICTION_LAW(HsN, HERTZ_STIFFNESS, TANGENTIAL_NO_HISTORY)
FRICTION_LAW(HkH, HOOKE, TANGENTIAL_HISTORY)
FRICTION_LAW(HkN, HOOKE, TANGENTIAL_NO_HISTORY)
FRICTION_LAW(KsH, HOOKE_STIFFNESS, TANGENTIAL_HISTORY)
FRICTION_LAW(KsN, HOOKE_STIFFNESS, TANGENTIAL_NO_HISTORY)

// The settings of the contact model `cm`, if `is_wall` is what the model says of itself.
template <class CM, class NormalTag, class TangentialTag, class SurfaceTag>
Out settings_of_model(CM& cm, bool is_wall) {
  Out o;
  if (cm.is_wall() != is_wall) {
    o.problem = "the contact model's wall flag is not where the headers put it";
    return o;
  }
  const ContactModelBase* base = &cm;
  if (!(settings_of(cm.*member(NormalTag{}), base, o) && settings_of(cm.*member(TangentialTag{}), base, o) &&
        settings_of(cm.*member(SurfaceTag{}), base, o)))
    o.settings.clear();
  unique(o);
  return o;
}

// The implementation `impl` (of a pair style or a wall) if it is the law's, by its type's name.
template <class Impl, class Object>
Object* as_law(Impl* impl) {
  return impl && std::strcmp(typeid(*impl).name(), typeid(Object).name()) == 0 ? static_cast<Object*>(impl)
                                                                                : nullptr;
}

#define FRICTION_TRY_PAIR(N)                                                                                    \
  if (auto* p = as_law<LIGGGHTS::PairStyles::IGranularPairStyle, Law_##N::Pair>(impl))                        \
    return settings_of_model<Law_##N::CM, Normal_##N, Tangential_##N, Surface_##N>(p->*member(PairModel_##N{}), \
                                                                                   false);
#define FRICTION_TRY_WALL(N)                                                                                    \
  if (auto* w = as_law<LIGGGHTS::Walls::IGranularWall, Law_##N::Wall>(impl))                                  \
    return settings_of_model<Law_##N::CM, Normal_##N, Tangential_##N, Surface_##N>(w->*member(WallModel_##N{}), \
                                                                                   true);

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
  FRICTION_TRY_PAIR(HzH) FRICTION_TRY_PAIR(HzN) FRICTION_TRY_PAIR(HsH) FRICTION_TRY_PAIR(HsN)
  FRICTION_TRY_PAIR(HkH) FRICTION_TRY_PAIR(HkN) FRICTION_TRY_PAIR(KsH) FRICTION_TRY_PAIR(KsN)
  none.problem = "its contact model is none of the laws whose settings compute dissipation reads";
  return none;
}

ContactModelSettings read_model_settings(LAMMPS_NS::FixWallGran* wall) {
  LIGGGHTS::Walls::IGranularWall* impl = wall->*member(WallImpl{});
  FRICTION_TRY_WALL(HzH) FRICTION_TRY_WALL(HzN) FRICTION_TRY_WALL(HsH) FRICTION_TRY_WALL(HsN)
  FRICTION_TRY_WALL(HkH) FRICTION_TRY_WALL(HkN) FRICTION_TRY_WALL(KsH) FRICTION_TRY_WALL(KsN)
  ContactModelSettings none;
  none.problem = "its contact model is none of the laws whose settings compute dissipation reads";
  return none;
}

}  // namespace friction_liggghts
