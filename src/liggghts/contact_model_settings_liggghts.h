// The on/off settings of the contact model that a LIGGGHTS 3.8 pair style
// (`pair_style gran model M tangential T ... tangential_damping off ...`) or
// a `fix wall/gran` uses, read from the engine's own model objects, not from
// keywords a user repeats: `tangential_damping`, `limitForce`, hooke's
// `viscous` and `ktToKnUser`, hooke/stiffness's `absolute_damping`,
// `computeElasticPotential`, `computeDissipatedEnergy`, the `heating_*` and
// `disable*WhenBonded` switches, the rolling models' `torsionTorque`, each by
// its LIGGGHTS keyword (and where epsd2 keeps its stored torque).
//
// LIGGGHTS parses them into private members of its model templates
// (normal_model_*.h, tangential_model_*.h, surface_model_default.h) and keeps
// no list: contact_model_settings_liggghts.cpp reaches them as
// src/register_styles.cpp reaches Modify's style maps (an explicit template
// instantiation may name a private member), for the laws compute dissipation
// supports (model hertz, hertz/stiffness, hooke, hooke/stiffness; tangential
// history, no_history; rolling_friction off, cdt, epsd2; cohesion off, sjkr,
// sjkr2; surface default; and hooke/hysteresis, read as hooke's settings), in LIGGGHTS' whitelisted (templated) contact models and in its
// generic one (combinations its build did not whitelist), and
// checks that what it reads is laid out as the headers say (the model's own
// back pointers and its is_wall flag) before it trusts a value.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {
class PairGran;
class FixWallGran;
}

namespace friction_liggghts {

struct ContactModelSettings {
  std::string problem;  // "": read; else why they could not be read (then `settings` is empty)
  std::vector<std::pair<std::string, bool>> settings;  // every on/off setting, by its LIGGGHTS keyword
  int rolling_history_offset = -1;  // epsd2: where its stored torque sits in a contact's history; else -1
  int normal_history_offset = -1;   // hooke/hysteresis: where its deltaMax sits; else -1
  int shear_history_offset = -1;    // tangential history: where its shear sits; else -1
  // The setting's value; false for a name the model does not have.
  bool on(const std::string& name) const {
    for (const auto& s : settings)
      if (s.first == name) return s.second;
    return false;
  }
  bool has(const std::string& name) const {
    for (const auto& s : settings)
      if (s.first == name) return true;
    return false;
  }
};

ContactModelSettings read_model_settings(LAMMPS_NS::PairGran* pair);
ContactModelSettings read_model_settings(LAMMPS_NS::FixWallGran* wall);

}  // namespace friction_liggghts
