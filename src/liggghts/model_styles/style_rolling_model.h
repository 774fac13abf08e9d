// See style_normal_model.h.
#include "rolling_model_cdt.h"
#include "rolling_model_epsd2.h"
