// IPOPT's return codes as a SolveStatus, shared by the P1 and P2 backends.
#pragma once

#include <string>

#include <IpReturnCodes.hpp>

#include "planner/solve_status.h"

namespace tiltwing {

/// Maps IPOPT's outcome to a status and, for anything but success, a message a user can act on;
/// `section` names the scenario section whose max_iter / tol settings apply (e.g. "p1", "tube").
SolveStatus ipoptStatus(Ipopt::ApplicationReturnStatus st, const std::string& section, std::string* msg);

}  // namespace tiltwing
