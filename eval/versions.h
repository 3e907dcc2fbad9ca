// This build's version and those of the libraries it runs on, for `tiltwing --version` and the run report.
#pragma once

#include <string>

namespace tiltwing {

/// One line per component: "tiltwing 0.1.0", then MuJoCo, IPOPT, NLopt, GLPK, Eigen and libav.
std::string versionText();

}  // namespace tiltwing
