// Registers this package's styles (fix pressure/wall, ...) in a LIGGGHTS
// instance. Call it after constructing LAMMPS_NS::LAMMPS and before the input
// script is read; programs that embed LIGGGHTS link the `friction_styles`
// library and call this once per instance.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace friction {
void register_styles(LAMMPS_NS::LAMMPS* lmp);
}
