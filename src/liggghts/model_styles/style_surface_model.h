// See style_normal_model.h.
#include "surface_model_default.h"
