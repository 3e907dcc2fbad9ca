#include "python/observation.h"

#include <cmath>

namespace tiltwing::python {

namespace py = pybind11;

Observation observe(double t, const mjData* d, const AircraftIndices& ix) {
  Observation o;
  o.t = t;
  o.x = d->qpos[ix.qpos_x];
  o.alt = d->qpos[ix.qpos_z];
  o.theta = d->qpos[ix.qpos_pitch];
  o.iw = d->qpos[ix.qpos_tilt];
  o.vx = d->qvel[ix.dof_x];
  o.vz = d->qvel[ix.dof_z];
  o.theta_rate = d->qvel[ix.dof_pitch];
  o.iw_rate = d->qvel[ix.dof_tilt];
  return o;
}

py::dict stateDict(const Observation& o) {
  py::dict s;
  s["t"] = o.t;
  s["x"] = o.x;
  s["alt"] = o.alt;
  s["vx"] = o.vx;
  s["vz"] = o.vz;
  s["V"] = std::hypot(o.vx, o.vz);
  s["gamma"] = std::atan2(o.vz, o.vx);
  s["theta"] = o.theta;
  s["iw"] = o.iw;
  s["theta_rate"] = o.theta_rate;
  s["iw_rate"] = o.iw_rate;
  return s;
}

py::dict referenceDict(const ReferenceSample& r) {
  py::dict d;
  d["x"] = r.x;
  d["alt"] = r.alt;
  d["vx"] = r.vx;
  d["vz"] = r.vz;
  d["V"] = r.v;
  d["gamma"] = r.gamma;
  d["iw"] = r.iw;
  d["iw_rate"] = r.iw_rate;
  d["T"] = r.thrust;
  d["M"] = r.torque;
  return d;
}

}  // namespace tiltwing::python
