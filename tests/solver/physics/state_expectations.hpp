// GoogleTest expectations on flow states, shared by the flux and boundary tests.
#pragma once

#include <gtest/gtest.h>

#include "solver/physics/state.hpp"

namespace vft::solver {

// |a - b| <= rel * scale, component by component.
inline void expect_states_close(const State& a, const State& b, const State& scale, double rel,
                                const char* what) {
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(a[k], b[k], rel * scale[k]) << what << ", component " << k;
  }
}

}  // namespace vft::solver
