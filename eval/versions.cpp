#include "eval/versions.h"

#include <Eigen/Core>
#include <IpoptConfig.h>
#include <glpk.h>
#include <mujoco/mujoco.h>
#include <nlopt.h>

extern "C" {
#include <libavutil/avutil.h>
}

#ifndef TILTWING_VERSION
#define TILTWING_VERSION "unknown"
#endif

namespace tiltwing {

std::string versionText() {
  int nl_major = 0, nl_minor = 0, nl_bugfix = 0;
  nlopt_version(&nl_major, &nl_minor, &nl_bugfix);
  std::string s = std::string("tiltwing ") + TILTWING_VERSION + "\n";
  // the libraries as loaded at run time where they say so, else as compiled against
  s += std::string("MuJoCo ") + mj_versionString() + "\n";
  s += std::string("IPOPT ") + IPOPT_VERSION + "\n";
  s += "NLopt " + std::to_string(nl_major) + "." + std::to_string(nl_minor) + "." + std::to_string(nl_bugfix) + "\n";
  s += std::string("GLPK ") + glp_version() + "\n";
  s += "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
       std::to_string(EIGEN_MINOR_VERSION) + "\n";
  s += std::string("libav (FFmpeg) ") + av_version_info() + "\n";
  return s;
}

}  // namespace tiltwing
