#include "sim/model_check.h"

#include <cmath>
#include <cstring>
#include <type_traits>

#include <mujoco/mjxmacro.h>

#include "sim/aircraft_loader.h"

namespace tiltwing {

namespace {

// the element an mjModel array row belongs to, from the field's prefix and row count
// (body_pos has a row per body; mesh_vert has one per vertex, which names no element)
struct Kind {
  const char* prefix;
  const char* rows;
  mjtObj type;
};
const Kind kKinds[] = {{"body_", "nbody", mjOBJ_BODY},         {"jnt_", "njnt", mjOBJ_JOINT},
                       {"geom_", "ngeom", mjOBJ_GEOM},         {"site_", "nsite", mjOBJ_SITE},
                       {"cam_", "ncam", mjOBJ_CAMERA},         {"light_", "nlight", mjOBJ_LIGHT},
                       {"mesh_", "nmesh", mjOBJ_MESH},         {"hfield_", "nhfield", mjOBJ_HFIELD},
                       {"tex_", "ntex", mjOBJ_TEXTURE},        {"mat_", "nmat", mjOBJ_MATERIAL},
                       {"eq_", "neq", mjOBJ_EQUALITY},         {"tendon_", "ntendon", mjOBJ_TENDON},
                       {"actuator_", "nu", mjOBJ_ACTUATOR},    {"sensor_", "nsensor", mjOBJ_SENSOR},
                       {"numeric_", "nnumeric", mjOBJ_NUMERIC}, {"key_", "nkey", mjOBJ_KEY}};

std::string describe(const mjModel* m, const char* field, const char* rows, long index, long cols) {
  std::string s = std::string(field) + "[" + std::to_string(index) + "]";
  for (const Kind& k : kKinds) {
    const size_t len = std::strlen(k.prefix);
    if (std::strncmp(field, k.prefix, len) != 0 || std::strcmp(rows, k.rows) != 0 || cols <= 0) continue;
    const char* name = mj_id2name(m, k.type, static_cast<int>(index / cols));
    if (name && name[0]) s += " (" + std::string(k.prefix, len - 1) + " '" + name + "')";
  }
  // custom numerics share one data array
  if (std::strcmp(field, "numeric_data") == 0) {
    for (int id = 0; id < m->nnumeric; ++id) {
      if (index >= m->numeric_adr[id] && index < m->numeric_adr[id] + m->numeric_size[id]) {
        const char* name = mj_id2name(m, mjOBJ_NUMERIC, id);
        if (name) s += " (numeric '" + std::string(name) + "')";
      }
    }
  }
  return s;
}

template <class T>
long firstNonFinite(const T* a, long n) {
  for (long i = 0; i < n; ++i) {
    if (!std::isfinite(static_cast<double>(a[i]))) return i;
  }
  return -1;
}

}  // namespace

std::string firstNonFiniteField(const mjModel* m) {
#define X(type, name)                                                        \
  if (!std::isfinite(static_cast<double>(m->opt.name))) return "option " #name;
  MJOPTION_FLOATS
#undef X
#define X(name, size)                                                        \
  if (long i = firstNonFinite(m->opt.name, size); i >= 0) return "option " #name "[" + std::to_string(i) + "]";
  MJOPTION_VECTORS
#undef X
  MJMODEL_POINTERS_PREAMBLE(m)
  // only the floating-point arrays: the integer ones cannot hold a NaN
#define X(type, name, nr, nc)                                                \
  if (std::is_floating_point<type>::value) {                                 \
    const long cols = static_cast<long>(nc);                                 \
    const long i = firstNonFinite(m->name, static_cast<long>(m->nr) * cols); \
    if (i >= 0) return describe(m, #name, #nr, i, cols);                          \
  }
  MJMODEL_POINTERS
#undef X
  // the preamble declares every column count; not all of them are used by floating-point arrays
  (void)nuser_body, (void)nuser_jnt, (void)nuser_geom, (void)nuser_site, (void)nuser_cam;
  (void)nuser_tendon, (void)nuser_actuator, (void)nuser_sensor, (void)nq, (void)nv, (void)na, (void)nu;
  (void)nmocap;
  return "";
}

void requireFiniteModel(const mjModel* m, const std::string& source) {
  const std::string bad = firstNonFiniteField(m);
  if (!bad.empty()) throw ModelError(source + ": the model holds a NaN or an infinity in " + bad);
  if (!(m->opt.timestep > 0)) throw ModelError(source + ": <option timestep> must be positive");
}

}  // namespace tiltwing
