// See style_normal_model.h: no cohesion model is read.
