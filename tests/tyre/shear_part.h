// The shear part of a model's net Fx (tyre/tyre_model.h): the net force plus the compaction
// resistance the model reports inside it. The seed's closed forms (eq. 2.29, 2.40-2.53, 4.15) are
// sums of shear stresses, so the tests compare them with this part; tests/tyre/test_compaction.cpp
// checks the compaction resistance itself against Bekker's closed form.
#pragma once

#include "tyre/tyre_model.h"

namespace offroad::test {
inline double shear_fx(const tyre::TyreForces& f) { return f.fx_N.value() + f.rolling_resistance_N.value_or(0.0); }
}  // namespace offroad::test
