// See style_normal_model.h: no rolling model is read.
