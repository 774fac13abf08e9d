// The contact models compute dissipation reads the settings of (LIGGGHTS 3.8
// generates this list at its build and does not install it).
#include "normal_model_hertz.h"
#include "normal_model_hertz_stiffness.h"
#include "normal_model_hooke.h"
#include "normal_model_hooke_hysteresis.h"
#include "normal_model_hooke_stiffness.h"
