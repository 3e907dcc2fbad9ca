#include "sim/aircraft_loader.h"

#include <cmath>
#include <filesystem>
#include <vector>

#include "sim/model_check.h"
#include "sim/mujoco_messages.h"

namespace tiltwing {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::vector<double> numeric(const mjModel* m, const char* name, int size, const std::string& src) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0) throw ModelError(src + ": missing <custom><numeric name=\"" + name + "\">");
  if (m->numeric_size[id] != size) {
    throw ModelError(src + ": numeric '" + name + "' must have " + std::to_string(size) +
                     " value(s), has " + std::to_string(m->numeric_size[id]));
  }
  std::vector<double> v(m->numeric_data + m->numeric_adr[id], m->numeric_data + m->numeric_adr[id] + size);
  for (double x : v) {
    if (!std::isfinite(x)) throw ModelError(src + ": numeric '" + name + "' is not finite");
  }
  return v;
}

double positive(const mjModel* m, const char* name, const std::string& src) {
  const double v = numeric(m, name, 1, src)[0];
  if (!(v > 0)) throw ModelError(src + ": numeric '" + name + "' must be positive");
  return v;
}

void range(const mjModel* m, const char* name, const std::string& src, double scale, double* lo, double* hi) {
  const auto v = numeric(m, name, 2, src);
  if (!(v[0] < v[1])) throw ModelError(src + ": numeric '" + std::string(name) + "' needs lower < upper");
  *lo = v[0] * scale;
  *hi = v[1] * scale;
}

}  // namespace

int requireId(const mjModel* m, mjtObj type, const char* name, const std::string& source) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    const char* kind = type == mjOBJ_BODY ? "body" : type == mjOBJ_JOINT ? "joint" : type == mjOBJ_ACTUATOR ? "actuator"
                       : type == mjOBJ_SITE ? "site" : type == mjOBJ_GEOM ? "geom" : "element";
    throw ModelError(source + ": missing " + std::string(kind) + " '" + name + "'");
  }
  return id;
}

UniqueMjModel loadModel(const std::string& path) {
  // MuJoCo reads the whole file first: /dev/zero or a FIFO would never end
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw ModelError(path + ": cannot load MJCF model: not a regular file");
  }
  // and reads it whole: a bound like the scenario's (the shipped models are under 100 KiB)
  constexpr std::uintmax_t kMaxModelBytes = 16u << 20;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxModelBytes) {
    throw ModelError(path + ": cannot load MJCF model: the file is larger than 16 MiB, the limit for a model");
  }
  char err[1024] = "";
  UniqueMjModel m;
  std::string warning;
  {
    // the parser's warnings (e.g. "XML contains a 'NaN'") are kept for the message, not printed
    MujocoMessageGuard messages;
    try {
      m.reset(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
    } catch (const MujocoError& e) {
      throw ModelError(path + ": cannot load MJCF model: " + e.what());
    }
    if (messages.warningCount() > 0) warning = messages.firstWarning();
  }
  if (!m) throw ModelError(path + ": cannot load MJCF model: " + (err[0] ? err : "unknown error"));
  try {
    requireFiniteModel(m.get(), path);
  } catch (const ModelError& e) {
    throw ModelError(std::string(e.what()) + (warning.empty() ? "" : " (MuJoCo: " + warning + ")"));
  }
  return m;
}

AircraftParams readAircraftParams(const mjModel* m, const std::string& src) {
  requireFiniteModel(m, src);  // also models built or perturbed in memory
  AircraftParams p;
  p.rho = positive(m, "aero_rho", src);
  p.wing_area = positive(m, "aero_wing_area", src);
  p.b0 = numeric(m, "aero_b0", 1, src)[0];
  p.b1 = positive(m, "aero_b1_per_deg", src);
  p.a0 = numeric(m, "aero_a0", 1, src)[0];
  p.a1 = numeric(m, "aero_a1_per_deg", 1, src)[0];
  p.a2 = numeric(m, "aero_a2_per_deg2", 1, src)[0];
  p.disk_area = positive(m, "prop_disk_area", src);
  const double n = positive(m, "prop_count", src);
  if (n != std::floor(n)) throw ModelError(src + ": numeric 'prop_count' must be a whole number");
  p.prop_count = static_cast<int>(n);
  p.thrust_max = positive(m, "limit_thrust_max", src);
  range(m, "limit_torque", src, 1.0, &p.torque_min, &p.torque_max);
  p.speed_max = positive(m, "limit_speed_max", src);
  p.gravity = -m->opt.gravity[2];
  if (!(p.gravity > 0)) throw ModelError(src + ": <option gravity> must point down (negative z)");
  range(m, "limit_accel_g", src, p.gravity, &p.accel_min, &p.accel_max);
  range(m, "limit_alpha_deg", src, kDegToRad, &p.alpha_min, &p.alpha_max);
  range(m, "limit_gamma_deg", src, kDegToRad, &p.gamma_min, &p.gamma_max);
  range(m, "limit_iw_deg", src, kDegToRad, &p.iw_min, &p.iw_max);
  if (p.torque_min > 0 || p.torque_max < 0) throw ModelError(src + ": 'limit_torque' must bracket 0");
  if (p.accel_min >= 0 || p.accel_max <= 0) throw ModelError(src + ": 'limit_accel_g' must bracket 0");

  // mass and wing inertia come from the bodies, read through the joint-space mass matrix at qpos0
  requireId(m, mjOBJ_BODY, "fuselage", src);
  requireId(m, mjOBJ_BODY, "wing", src);
  const int jx = requireId(m, mjOBJ_JOINT, "slide_x", src);
  const int jt = requireId(m, mjOBJ_JOINT, "tilt", src);
  if (m->jnt_type[jx] != mjJNT_SLIDE) throw ModelError(src + ": joint 'slide_x' must be a slide joint");
  if (m->jnt_type[jt] != mjJNT_HINGE) throw ModelError(src + ": joint 'tilt' must be a hinge joint");
  UniqueMjData d(mj_makeData(m));
  mj_forward(m, d.get());
  std::vector<mjtNum> full(static_cast<size_t>(m->nv) * m->nv);
  mj_fullM(m, full.data(), d->qM);
  const int dx = m->jnt_dofadr[jx], dt = m->jnt_dofadr[jt];
  p.mass = full[static_cast<size_t>(dx) * m->nv + dx] - m->dof_armature[dx];
  p.wing_inertia = full[static_cast<size_t>(dt) * m->nv + dt] - m->dof_armature[dt];
  if (!(p.mass > 0) || !(p.wing_inertia > 0)) throw ModelError(src + ": mass and wing inertia must be positive");
  return p;
}

AircraftParams loadAircraftParams(const std::string& path) {
  UniqueMjModel m = loadModel(path);
  return readAircraftParams(m.get(), path);
}

}  // namespace tiltwing
