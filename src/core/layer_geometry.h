// Geometry of the flowing layer: the part of a sphere inside a slab.
#pragma once

namespace friction {

// Volume of the sphere of radius r centred at height y that lies between the
// planes y = lo and y = hi (lo <= hi) [length^3]: the integral of the disc area
// pi (r^2 - (t - y)^2) over t in [max(lo, y - r), min(hi, y + r)].
double sphere_volume_in_slab(double y, double r, double lo, double hi);

}  // namespace friction
