#include "python/observation.h"

#include <cmath>

namespace tiltwing::python {

namespace py = pybind11;

Observation observe(double t, const mjData* d, const AircraftIndices& ix) {
  Observation o;
  static_cast<MeasuredState&>(o) = measuredState(d, ix);
  o.t = t;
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
