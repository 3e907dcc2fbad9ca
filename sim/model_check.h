// Numerical sanity of a compiled MuJoCo model: MuJoCo 2.2.2 accepts "nan" and "inf" in MJCF
// attributes with only a warning, and a NaN in a geometry, an inertia or the time step would
// otherwise surface much later as a diverging simulation or a black video.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace tiltwing {

/// The first non-finite number in the model's options and arrays, as "field[index] (element 'name')";
/// empty if every number is finite.
std::string firstNonFiniteField(const mjModel* m);

/// Throws ModelError naming `source` and the field if the model holds a NaN or an infinity, or if
/// its time step is not positive.
void requireFiniteModel(const mjModel* m, const std::string& source);

}  // namespace tiltwing
