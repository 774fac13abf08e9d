// The every-step energy ledger of compute dissipation on LIGGGHTS 3.8 (issue
// 25): the sums the package's wrapper contact models (ledger_models_liggghts.h)
// book inside LIGGGHTS' own force pass, read by the compute. No LIGGGHTS
// model headers here.
//
// Booking: in the real force pass only (PairGran's computeflag && shearupdate;
// not in a run's set-up pass, not in compute pair/gran/local's pass), each
// grain-grain contact once over the ranks (newton off lists a pair of a local
// and a ghost atom on both ranks: it is booked where j is local or tag i <
// tag j, as the sample pass keeps it), the powers in the force pass's own
// state: x(t+dt), v(t+dt/2), the tangential history of the step. The
// elastic energy is booked in every pass that computes forces (the set-up's
// too: the ledger's starting value).
#pragma once

namespace LAMMPS_NS {
class PairGran;
}

namespace friction_liggghts {

// One force pass's sums over this rank's booked contacts.
struct LedgerStep {
  double gn = 0.0;        // normal dashpot power, gamman vn^2 [energy/time]
  double gamma_t = 0.0;   // tangential dashpot power of the sticking contacts, gammat |vt|^2
  double gs_act = 0.0;    // sliding: -F_t . v_t (the friction force's actual power)
  double gs_paper = 0.0;  // sliding: |F_t| |v_t| (the paper's form; not in the closure)
  double stick = 0.0;     // sticking: -F_t^spring . v_t, the tangential springs' work rate (elastic, not dissipated)
  double elastic = 0.0;   // the normal springs' energy, 0.4 F_n^el deltan (Hertz) [energy]
  double contacts = 0.0, sliding = 0.0;
  double booked = 0.0;    // 1 if a real force pass booked these sums (rates), else 0
  double elastic_booked = 0.0;  // 1 if any pass booked the elastic energy
};
constexpr int kLedgerStepValues = 10;

struct LedgerState {
  bool on = false;  // set by a compute dissipation with `ledger yes`; off: the wrappers add one test per contact
  LedgerStep step;  // the current pass's sums (reset by the compute after reading them)
  bool books = false;  // the normal wrapper's decision for the current contact, which the tangential one reuses
};
// This process's ledger (one LIGGGHTS instance per process).
extern LedgerState g_ledger;

// Registers the wrappers under LIGGGHTS' stock names, replacing its built-in
// pair styles of the same models: `pair_style gran model hertz/stiffness
// tangential history` and `model hertz tangential history` (no cohesion, no
// rolling friction, surface default). Forces are the stock models' (the
// wrappers call them and only add the booking). Call once per process before
// a LIGGGHTS input defines the pair style.
void register_ledger_models();
// The models the wrappers cover, for messages.
const char* ledger_models_text();
// Whether the pair style's contact model is one of the wrappers.
bool pair_has_ledger(LAMMPS_NS::PairGran* pair);

}  // namespace friction_liggghts
