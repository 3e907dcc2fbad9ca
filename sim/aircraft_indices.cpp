#include "sim/aircraft_indices.h"

#include <limits>

#include "sim/aircraft_loader.h"

namespace tiltwing {

AircraftIndices findAircraftIndices(const mjModel* m, const std::string& src) {
  AircraftIndices ix;
  ix.body_wing = requireId(m, mjOBJ_BODY, "wing", src);
  ix.site_aero = requireId(m, mjOBJ_SITE, "aero_centre", src);
  ix.site_thrust = requireId(m, mjOBJ_SITE, "thrust_site", src);
  ix.act_thrust = requireId(m, mjOBJ_ACTUATOR, "thrust", src);
  ix.act_tilt = requireId(m, mjOBJ_ACTUATOR, "tilt_torque", src);
  ix.act_pitch = requireId(m, mjOBJ_ACTUATOR, "pitch_hold", src);
  const char* joints[4] = {"slide_x", "slide_z", "pitch", "tilt"};
  int* qpos[4] = {&ix.qpos_x, &ix.qpos_z, &ix.qpos_pitch, &ix.qpos_tilt};
  int* dof[4] = {&ix.dof_x, &ix.dof_z, &ix.dof_pitch, &ix.dof_tilt};
  for (int i = 0; i < 4; ++i) {
    const int j = requireId(m, mjOBJ_JOINT, joints[i], src);
    const int type = m->jnt_type[j];
    if (type != (i < 2 ? mjJNT_SLIDE : mjJNT_HINGE)) {
      throw ModelError(src + ": joint '" + joints[i] + "' must be a " + (i < 2 ? "slide" : "hinge") + " joint");
    }
    *qpos[i] = m->jnt_qposadr[j];
    *dof[i] = m->jnt_dofadr[j];
    // the state vector is read as qpos and qvel side by side
    if (*qpos[i] != *dof[i]) throw ModelError(src + ": joint '" + joints[i] + "' has qpos and dof addresses that differ");
  }
  // the simulator reads the thrust as the thrust actuator's control: a unit motor along the site z axis
  const mjtNum* g = m->actuator_gear + 6 * ix.act_thrust;
  if (g[0] != 0 || g[1] != 0 || g[2] != 1 || g[3] != 0 || g[4] != 0 || g[5] != 0 ||
      m->actuator_gainprm[mjNGAIN * ix.act_thrust] != 1 || m->actuator_biastype[ix.act_thrust] != mjBIAS_NONE) {
    throw ModelError(src + ": actuator 'thrust' must be a motor with gear \"0 0 1 0 0 0\"");
  }
  if (m->nq != 4 || m->nv != 4 || m->na != 0) throw ModelError(src + ": the simulator expects exactly the 4 joints and no actuator state");
  return ix;
}

void controlRange(const mjModel* m, int id, double* lo, double* hi) {
  if (m->actuator_ctrllimited[id]) {
    *lo = m->actuator_ctrlrange[2 * id];
    *hi = m->actuator_ctrlrange[2 * id + 1];
  } else {
    *lo = -std::numeric_limits<double>::infinity();
    *hi = std::numeric_limits<double>::infinity();
  }
}

}  // namespace tiltwing
