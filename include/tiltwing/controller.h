/* The C interface of a tiltwing tracking-controller plugin: a shared library that tiltwing loads with
 * dlopen() when a scenario says `controller: {type: plugin, library: path.so, settings: {...}}`.
 * Plain C (C99 and C++); plain structs; no allocation crosses the boundary.
 *
 * Call sequence, per simulation (a batch runs many simulations, on several threads at once):
 *   1. tiltwing_controller_abi_version()  once per load; must return TILTWING_CONTROLLER_ABI_VERSION
 *   2. tiltwing_controller_create(init, err, errlen)  once per simulation, before its first tick
 *   3. tiltwing_controller_step(handle, in, out)  at every control tick (controller.rate_hz), in order
 *   4. tiltwing_controller_destroy(handle)  once, when the simulation ends (also after an error)
 *
 * Threads: several handles of one library live at the same time in one process, and step() is called
 * on different handles from different threads concurrently. A plugin must therefore keep all its state
 * in the handle (no writable globals). One handle is only ever used by one thread at a time.
 * Exceptions (C++ plugins) must never leave these functions: catch them and return an error status.
 *
 * Frame: x forward, z up (altitude), angles in radians; the pitch angle theta is positive nose up,
 * the tiltwing angle i_w is measured from the fuselage axis (0: wing forward, pi/2: wing up for hover).
 */
#ifndef TILTWING_CONTROLLER_H
#define TILTWING_CONTROLLER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Changes whenever any struct or function below changes; tiltwing refuses a library built against
 * another version. */
#define TILTWING_CONTROLLER_ABI_VERSION 1

/* Status codes of tiltwing_controller_step(). Any non-zero value stops the simulation with an error. */
#define TILTWING_CONTROLLER_OK 0
#define TILTWING_CONTROLLER_ERROR 1

/* The plan to track: n points of the planner's output, in time order. Every pointer holds n values
 * and stays valid (unchanged) until tiltwing_controller_destroy() of the handle created with it. */
typedef struct tiltwing_plan {
  size_t n;              /* number of points, >= 2 */
  const double* t;       /* time [s], increasing */
  const double* x;       /* horizontal position [m], forward positive */
  const double* alt;     /* altitude [m], up positive */
  const double* V;       /* airspeed along the path [m/s], >= 0 */
  const double* gamma;   /* flight-path angle [rad], climb positive */
  const double* iw;      /* tiltwing angle [rad] */
  const double* alpha_e; /* effective angle of attack of the wing [rad] */
  const double* T;       /* planned thrust [N], >= 0 (the feed-forward) */
  const double* M;       /* planned tilt torque on the wing hinge [N m], positive raises i_w; M[k]
                            acts from t[k] to t[k+1] */
} tiltwing_plan;

/* The aircraft's limits, as read from its model. */
typedef struct tiltwing_limits {
  double T_max;        /* largest thrust [N]; the smallest is 0 */
  double M_min;        /* smallest tilt torque [N m] (negative) */
  double M_max;        /* largest tilt torque [N m] */
  double alpha_min;    /* angle-of-attack range of the aircraft [rad] (the planner's own, tighter */
  double alpha_max;    /* bound on the effective angle of attack is a planner setting, not here) */
  double iw_min;       /* tiltwing angle range [rad] */
  double iw_max;
  double mass;         /* total mass [kg] */
  double wing_inertia; /* moment of inertia of the wing about its tilt hinge [kg m^2] */
  double gravity;      /* gravitational acceleration [m/s^2], > 0 */
} tiltwing_limits;

/* One entry of the scenario's `controller.settings`: a number, or else a string. */
typedef struct tiltwing_setting {
  const char* key;     /* the YAML key, NUL-terminated */
  int is_number;       /* 1: `number` holds the value (and `text` its spelling); 0: a string */
  double number;       /* the value if is_number, else 0 */
  const char* text;    /* the value as written in the YAML, NUL-terminated */
} tiltwing_setting;

/* What create() gets; every pointer is valid until destroy() of the handle. */
typedef struct tiltwing_controller_init {
  int abi_version;                 /* TILTWING_CONTROLLER_ABI_VERSION */
  double rate_hz;                  /* control rate: step() is called every 1/rate_hz seconds */
  tiltwing_plan plan;
  tiltwing_limits limits;
  size_t setting_count;            /* at most 64 */
  const tiltwing_setting* settings;
} tiltwing_controller_init;

/* The plan's reference at the tick's time (interpolated as tiltwing's own controllers see it). */
typedef struct tiltwing_reference {
  double x, alt;      /* position [m] */
  double vx, vz;      /* velocity V (cos gamma, sin gamma) [m/s], forward and up positive */
  double V, gamma;    /* speed [m/s], flight-path angle [rad] */
  double iw;          /* tiltwing angle [rad] */
  double iw_rate;     /* its rate [rad/s] */
  double T;           /* feed-forward thrust [N] */
  double M;           /* feed-forward tilt torque [N m] */
} tiltwing_reference;

/* One control tick: the time, the aircraft's state (what tiltwing's own controllers see; never the
 * wind) and the reference at that time. */
typedef struct tiltwing_controller_input {
  double t;           /* time [s] */
  double x, alt;      /* position [m], forward and up positive */
  double theta;       /* fuselage pitch angle [rad], nose up positive */
  double iw;          /* tiltwing angle [rad] */
  double vx, vz;      /* velocity over the ground [m/s], forward and up positive */
  double theta_rate;  /* pitch rate [rad/s] */
  double iw_rate;     /* tilt rate [rad/s] */
  tiltwing_reference ref;
} tiltwing_controller_input;

/* What step() returns: the commands, before tiltwing clamps them to [0, T_max] and [M_min, M_max].
 * Both must be finite. */
typedef struct tiltwing_controller_output {
  double T;           /* thrust [N] */
  double M;           /* tilt torque [N m], positive raises i_w */
} tiltwing_controller_output;

/* Opaque per-simulation state of a plugin. */
typedef struct tiltwing_controller tiltwing_controller;

/* Exported entry points (unmangled names; the typedefs are for dlsym()). */

/* The ABI version the library was built against: return TILTWING_CONTROLLER_ABI_VERSION. */
int tiltwing_controller_abi_version(void);
/* Creates a handle; on failure returns NULL and writes a NUL-terminated reason into err (errlen bytes). */
tiltwing_controller* tiltwing_controller_create(const tiltwing_controller_init* init, char* err, size_t errlen);
/* One tick: fills *out; returns TILTWING_CONTROLLER_OK, or another status to stop the simulation. */
int tiltwing_controller_step(tiltwing_controller* handle, const tiltwing_controller_input* in,
                             tiltwing_controller_output* out);
/* Frees a handle from create(); never called with NULL. */
void tiltwing_controller_destroy(tiltwing_controller* handle);

typedef int (*tiltwing_controller_abi_version_fn)(void);
typedef tiltwing_controller* (*tiltwing_controller_create_fn)(const tiltwing_controller_init*, char*, size_t);
typedef int (*tiltwing_controller_step_fn)(tiltwing_controller*, const tiltwing_controller_input*,
                                           tiltwing_controller_output*);
typedef void (*tiltwing_controller_destroy_fn)(tiltwing_controller*);

#ifdef __cplusplus
}
#endif

#endif /* TILTWING_CONTROLLER_H */
