// The linear solver every IPOPT solve of the planner uses, set in one place.
#pragma once

#include <IpOptionsList.hpp>

namespace tiltwing {

/// Selects MUMPS (the only linear solver in Debian's IPOPT) with the AMD ordering. MUMPS's automatic
/// ordering is SCOTCH on large KKT matrices, whose random numbers differ from one solve and one run to the
/// next, and so did the last digits of the solutions (docs/hardening.md, Reproducibility). On P2's banded
/// KKT matrix AMD was also 2x faster; on P1 it takes the same time at N = 1000 and 2x at N = 8000, on the
/// refinement 6-12% more at N = 1000 and 32% more at 8000.
inline void useRepeatableMumps(Ipopt::OptionsList& o) {
  o.SetStringValue("linear_solver", "mumps");
  o.SetIntegerValue("mumps_pivot_order", 0);
}

}  // namespace tiltwing
