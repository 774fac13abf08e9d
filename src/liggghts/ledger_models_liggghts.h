// The ledger's wrapper contact models (ledger_liggghts.h): LIGGGHTS 3.8's
// hertz/stiffness, hertz and tangential history, each derived from the stock
// model, calling it unchanged and then booking the contact's powers into
// g_ledger when a compute dissipation asked for the ledger. Included by the
// files compiled against LIGGGHTS' contact model headers (their generated
// style lists on the include path): ledger_models_liggghts.cpp (the
// registration) and contact_model_settings_liggghts.cpp (which reads the
// wrappers' settings as the stock models').
//
// LIGGGHTS picks a model class by an id in 0..63; the wrappers take ids no
// LIGGGHTS model has (kLedger*), and the contact model built from them
// reports the stock style's hash code and model names (hashcode(),
// contact_match()), so restart files, neighbour requests and every name test
// see the stock style.
#pragma once

#include <cmath>

#include "atom.h"
#include "contact_models.h"
#include "update.h"

#include "liggghts/ledger_liggghts.h"

namespace friction_liggghts {
constexpr int kLedgerHertzStiffness = 60;  // normal ids unused by LIGGGHTS 3.8 (its largest: 12)
constexpr int kLedgerHertz = 61;
constexpr int kLedgerHistory = 60;  // tangential (LIGGGHTS': up to 4)

// reaching a private member of a stock model: an explicit instantiation may
// name it ([temp.explicit]/12), the friend function hands the pointer out
template <typename Tag, typename Tag::type M>
struct LedgerExpose {
  friend typename Tag::type member(Tag) { return M; }
};
struct LedgerHistoryOffset {
  using type = int LIGGGHTS::ContactModels::TangentialModel<LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>::*;
  friend type member(LedgerHistoryOffset);
};
struct LedgerCoeffFrict {
  using type = double** LIGGGHTS::ContactModels::TangentialModel<LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>::*;
  friend type member(LedgerCoeffFrict);
};

// a contact this rank books: j local, or the pair's copy with the smaller tag first
inline bool ledger_books(const LAMMPS_NS::Atom* atom, int i, int j) {
  return j < atom->nlocal || atom->tag[i] < atom->tag[j];
}

// The normal wrapper: the stock model's force, then (ledger on, a grain-grain
// contact booked here) the normal dashpot's power gamman vn^2 (real pass) and
// the Hertz spring's energy 0.4 kn deltan^2 (any pass that computes forces).
// limitForce is refused by the compute with the ledger.
template <int Stock>
class LedgerNormal : public LIGGGHTS::ContactModels::NormalModel<Stock> {
  using Base = LIGGGHTS::ContactModels::NormalModel<Stock>;

 public:
  using Base::Base;
  inline void surfacesIntersect(LIGGGHTS::SurfacesIntersectData& sd, LIGGGHTS::ForceData& fi,
                                LIGGGHTS::ForceData& fj) {
    Base::surfacesIntersect(sd, fi, fj);
    if (!g_ledger.on || !sd.computeflag || sd.is_wall) return;
    // (ContactModel calls the normal model before the tangential one, which reuses this)
    if (!(g_ledger.books = ledger_books(this->atom, sd.i, sd.j))) return;
    LedgerStep& s = g_ledger.step;
    s.elastic += 0.4 * sd.kn * sd.deltan * sd.deltan;  // both laws: F_n^el = kn deltan, kn ~ sqrt(deltan)
    s.elastic_booked = 1.0;
    if (!sd.shearupdate) return;
    s.gn += sd.gamman * sd.vn * sd.vn;
    s.contacts += 1.0;
    s.booked = 1.0;
  }
};

// The tangential wrapper: the displacement before the stock model updates
// it, the stock model, then its branch re-formed from that displacement with
// the stock model's own operations (the same bits): sticking, the spring
// -kt xi and the dashpot -gammat vt; sliding, the spring capped at mu |F_n|.
class LedgerHistory : public LIGGGHTS::ContactModels::TangentialModel<LIGGGHTS::ContactModels::TANGENTIAL_HISTORY> {
  using Base = LIGGGHTS::ContactModels::TangentialModel<LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>;

 public:
  using Base::Base;
  inline void surfacesIntersect(const LIGGGHTS::SurfacesIntersectData& sd, LIGGGHTS::ForceData& fi,
                                LIGGGHTS::ForceData& fj) {
    if (!g_ledger.on || !sd.computeflag || !sd.shearupdate || sd.is_wall || !g_ledger.books) {
      Base::surfacesIntersect(sd, fi, fj);
      return;
    }
    const double* shear = &sd.contact_history[this->*member(LedgerHistoryOffset{})];
    double xi[3] = {shear[0], shear[1], shear[2]};
    Base::surfacesIntersect(sd, fi, fj);
    const double dt = this->update->dt;
    const double* en = sd.en;
    xi[0] += sd.vtr1 * dt;
    xi[1] += sd.vtr2 * dt;
    xi[2] += sd.vtr3 * dt;
    const double rsht = xi[0] * en[0] + xi[1] * en[1] + xi[2] * en[2];
    xi[0] -= rsht * en[0];
    xi[1] -= rsht * en[1];
    xi[2] -= rsht * en[2];
    const double shrmag = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
    const double kt = sd.kt;
    const double spring[3] = {-(kt * xi[0]), -(kt * xi[1]), -(kt * xi[2])};
    const double vt[3] = {sd.vtr1, sd.vtr2, sd.vtr3};
    const double Ft_shear = kt * shrmag;
    const double Ft_friction = (this->*member(LedgerCoeffFrict{}))[sd.itype][sd.jtype] * std::fabs(sd.Fn);
    LedgerStep& s = g_ledger.step;
    if (Ft_shear > Ft_friction) {  // sliding: the stock model's capped force
      const double ratio = Ft_friction / Ft_shear;
      const double ft[3] = {spring[0] * ratio, spring[1] * ratio, spring[2] * ratio};
      s.gs_act -= ft[0] * vt[0] + ft[1] * vt[1] + ft[2] * vt[2];
      s.gs_paper += std::sqrt((ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]) * (vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]));
      s.sliding += 1.0;
    } else {
      s.gamma_t += sd.gammat * (vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
      s.stick -= spring[0] * vt[0] + spring[1] * vt[1] + spring[2] * vt[2];
    }
  }
};

// A contact model of wrappers that LIGGGHTS sees as the stock style `Stock`.
template <int Normal, class Stock>
class LedgerContactModel
    : public LIGGGHTS::ContactModels::ContactModel<LIGGGHTS::ContactModels::GranStyle<
          Normal, kLedgerHistory, LIGGGHTS::ContactModels::COHESION_OFF, LIGGGHTS::ContactModels::ROLLING_OFF,
          LIGGGHTS::ContactModels::SURFACE_DEFAULT>> {
  using Base = LIGGGHTS::ContactModels::ContactModel<LIGGGHTS::ContactModels::GranStyle<
      Normal, kLedgerHistory, LIGGGHTS::ContactModels::COHESION_OFF, LIGGGHTS::ContactModels::ROLLING_OFF,
      LIGGGHTS::ContactModels::SURFACE_DEFAULT>>;

 public:
  using Base::Base;
  using Ids = Base;  // the contact model of the wrappers' ids, which holds the models
  static const int64_t STYLE_HASHCODE = Stock::HASHCODE;
  int64_t hashcode() { return Stock::HASHCODE; }
  bool contact_match(const std::string mtype, const std::string model) {
    LIGGGHTS::ContactModels::Factory& f = LIGGGHTS::ContactModels::Factory::instance();
    if (mtype == "surface") return Stock::SURFACE == f.getSurfaceModelId(model);
    if (mtype == "normal") return Stock::MODEL == f.getNormalModelId(model);
    if (mtype == "cohesion") return Stock::COHESION == f.getCohesionModelId(model);
    if (mtype == "tangential") return Stock::TANGENTIAL == f.getTangentialModelId(model);
    if (mtype == "rolling_friction") return Stock::ROLLING == f.getRollingModelId(model);
    return false;
  }
};

}  // namespace friction_liggghts

// The wrappers as the model classes of their ids (LIGGGHTS' ContactModel
// holds NormalModel<Style::MODEL>, TangentialModel<Style::TANGENTIAL>).
namespace LIGGGHTS {
namespace ContactModels {
template <>
class NormalModel<friction_liggghts::kLedgerHertzStiffness> : public friction_liggghts::LedgerNormal<HERTZ_STIFFNESS> {
 public:
  using friction_liggghts::LedgerNormal<HERTZ_STIFFNESS>::LedgerNormal;
};
template <>
class NormalModel<friction_liggghts::kLedgerHertz> : public friction_liggghts::LedgerNormal<HERTZ> {
 public:
  using friction_liggghts::LedgerNormal<HERTZ>::LedgerNormal;
};
template <>
class TangentialModel<friction_liggghts::kLedgerHistory> : public friction_liggghts::LedgerHistory {
 public:
  using friction_liggghts::LedgerHistory::LedgerHistory;
};
}  // namespace ContactModels
}  // namespace LIGGGHTS

namespace friction_liggghts {
using StockHertzStiffnessHistory =
    LIGGGHTS::ContactModels::GranStyle<LIGGGHTS::ContactModels::HERTZ_STIFFNESS, LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>;
using StockHertzHistory =
    LIGGGHTS::ContactModels::GranStyle<LIGGGHTS::ContactModels::HERTZ, LIGGGHTS::ContactModels::TANGENTIAL_HISTORY>;
using LedgerHertzStiffnessModel = LedgerContactModel<kLedgerHertzStiffness, StockHertzStiffnessHistory>;
using LedgerHertzModel = LedgerContactModel<kLedgerHertz, StockHertzHistory>;
}  // namespace friction_liggghts
