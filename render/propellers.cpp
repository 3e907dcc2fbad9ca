#include "render/propellers.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tiltwing {

PropellerSpinner::PropellerSpinner(const mjModel* m, double thrust_max) : thrust_max_(std::max(thrust_max, 1.0)) {
  for (int i = 0;; ++i) {
    const int id = mj_name2id(m, mjOBJ_GEOM, ("prop_" + std::to_string(i)).c_str());
    if (id < 0) break;
    geoms_.push_back(id);
  }
  site_ = mj_name2id(m, mjOBJ_SITE, "thrust_site");
  wing_ = mj_name2id(m, mjOBJ_BODY, "wing");
}

void PropellerSpinner::advance(double thrust, double dt_play) {
  // a rotor's speed goes with the square root of its thrust; at full thrust a two-blade prop turns
  // 70 deg per 1/30 s frame, safely under the 90 deg at which its symmetry makes it look reversed
  const double frac = std::sqrt(std::clamp(thrust / thrust_max_, 0.0, 1.0));
  const double idle = 0.15;  // the props keep turning slowly at zero thrust
  const double max_rate = 70 * M_PI / 180 * 30;  // [rad/s] of playback
  angle_ = std::fmod(angle_ + (idle + (1 - idle) * frac) * max_rate * dt_play, 2 * M_PI);
}

void PropellerSpinner::apply(const mjData* d, mjvScene* scn) const {
  if (geoms_.empty()) return;
  double axis[3] = {1, 0, 0};
  if (site_ >= 0) {
    const mjtNum* R = d->site_xmat + 9 * site_;
    axis[0] = R[2], axis[1] = R[5], axis[2] = R[8];  // z column
  } else if (wing_ >= 0) {
    const mjtNum* R = d->xmat + 9 * wing_;
    axis[0] = R[0], axis[1] = R[3], axis[2] = R[6];  // x column
  }
  // rotation about the world axis by angle_ (Rodrigues), applied as R * geom mat
  mjtNum quat[4], rot[9];
  mju_axisAngle2Quat(quat, axis, angle_);
  mju_quat2Mat(rot, quat);
  for (int i = 0; i < scn->ngeom; ++i) {
    mjvGeom& g = scn->geoms[i];
    if (g.objtype != mjOBJ_GEOM || std::find(geoms_.begin(), geoms_.end(), g.objid) == geoms_.end()) continue;
    mjtNum m[9], out[9];
    for (int k = 0; k < 9; ++k) m[k] = g.mat[k];
    mju_mulMatMat(out, rot, m, 3, 3, 3);
    for (int k = 0; k < 9; ++k) g.mat[k] = static_cast<float>(out[k]);
  }
}

}  // namespace tiltwing
