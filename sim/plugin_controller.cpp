#include "sim/plugin_controller.h"

#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tiltwing/controller.h"
#include "sim/controller_registry.h"

namespace tiltwing {

SharedLibrary::SharedLibrary(const std::string& path) : path_(path) {
  if (path.empty()) throw PluginError("controller plugin: no library given (controller.library)");
  handle_ = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = ::dlerror();
    throw PluginError("controller plugin " + path + ": cannot load the library: " + (why ? why : "unknown reason"));
  }
}

SharedLibrary::~SharedLibrary() {
  if (handle_) ::dlclose(handle_);
}

void* SharedLibrary::symbol(const char* name) const {
  ::dlerror();  // clear: a symbol's address may legitimately be null, dlerror() tells
  void* p = ::dlsym(handle_, name);
  if (!p) throw PluginError("controller plugin " + path_ + ": missing symbol '" + name + "'");
  return p;
}

namespace {

std::string at(double t) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "t = %.3f s", t);
  return buf;
}

// the resolved entry points of one loaded library
struct PluginApi {
  tiltwing_controller_create_fn create = nullptr;
  tiltwing_controller_step_fn step = nullptr;
  tiltwing_controller_destroy_fn destroy = nullptr;
};

// one flight's plugin handle, destroyed with the flight
class PluginFlight : public ControllerFlight {
 public:
  PluginFlight(const std::string& path, const PluginApi& api, tiltwing_controller* h,
               const PlanReference& ref, const AircraftIndices& ix)
      : path_(path), api_(api), h_(h), ref_(ref), ix_(ix) {}
  ~PluginFlight() override { api_.destroy(h_); }

  ControlInputs compute(double t, const mjData* d) override {
    const ReferenceSample r = ref_.at(t);
    tiltwing_controller_input in{};
    const MeasuredState s = measuredState(d, ix_);
    in.t = t;
    in.x = s.x;
    in.alt = s.alt;
    in.theta = s.theta;
    in.iw = s.iw;
    in.vx = s.vx;
    in.vz = s.vz;
    in.theta_rate = s.theta_rate;
    in.iw_rate = s.iw_rate;
    in.ref = {r.x, r.alt, r.vx, r.vz, r.v, r.gamma, r.iw, r.iw_rate, r.thrust, r.torque};
    tiltwing_controller_output out{NAN, NAN};
    const int status = api_.step(h_, &in, &out);
    if (status != TILTWING_CONTROLLER_OK) {
      throw PluginError("controller plugin " + path_ + ": tiltwing_controller_step returned status " +
                        std::to_string(status) + " at " + at(t));
    }
    if (!std::isfinite(out.T)) {
      throw PluginError("controller plugin " + path_ + ": tiltwing_controller_step returned a non-finite output.T (" +
                        std::to_string(out.T) + ") at " + at(t));
    }
    if (!std::isfinite(out.M)) {
      throw PluginError("controller plugin " + path_ + ": tiltwing_controller_step returned a non-finite output.M (" +
                        std::to_string(out.M) + ") at " + at(t));
    }
    return {out.T, out.M};
  }

 private:
  std::string path_;
  PluginApi api_;
  tiltwing_controller* h_;
  const PlanReference& ref_;
  AircraftIndices ix_;
};

class PluginController : public Controller {
 public:
  explicit PluginController(const ControllerContext& c) : Controller(c), lib_(c.settings.library) {
    const auto version = reinterpret_cast<tiltwing_controller_abi_version_fn>(lib_.symbol("tiltwing_controller_abi_version"));
    api_.create = reinterpret_cast<tiltwing_controller_create_fn>(lib_.symbol("tiltwing_controller_create"));
    api_.step = reinterpret_cast<tiltwing_controller_step_fn>(lib_.symbol("tiltwing_controller_step"));
    api_.destroy = reinterpret_cast<tiltwing_controller_destroy_fn>(lib_.symbol("tiltwing_controller_destroy"));
    const int v = version();
    if (v != TILTWING_CONTROLLER_ABI_VERSION) {
      throw PluginError("controller plugin " + lib_.path() + ": tiltwing_controller_abi_version() is " +
                        std::to_string(v) + ", this tiltwing needs " +
                        std::to_string(TILTWING_CONTROLLER_ABI_VERSION) + " (rebuild it against include/tiltwing/controller.h)");
    }
    if (s_.plugin_settings.size() > kMaxPluginSettings) {
      throw PluginError("controller plugin " + lib_.path() + ": " + std::to_string(s_.plugin_settings.size()) +
                        " settings, at most " + std::to_string(kMaxPluginSettings));
    }
    // the arrays the plugin's plan points into: owned here, so valid for every handle's lifetime
    const Plan& p = ref_.plan();
    plan_ = {p.size(), p.t.data(), p.x.data(), p.alt.data(), p.v.data(), p.gamma.data(),
             p.iw.data(), p.alpha_e.data(), p.thrust.data(), p.torque.data()};
    const AircraftParams a = c.params ? *c.params : AircraftParams();
    limits_ = {hi_[0], lo_[1], hi_[1], a.alpha_min, a.alpha_max, a.iw_min, a.iw_max, a.mass, a.wing_inertia, a.gravity};
    for (const PluginSetting& e : s_.plugin_settings) {
      settings_.push_back({e.key.c_str(), e.is_number ? 1 : 0, e.is_number ? e.number : 0, e.text.c_str()});
    }
  }

  bool design(const mjModel*, double, std::string*) override { return true; }

  // a plugin's commands come from its per-flight handle only (startFlight)
  ControlInputs compute(double, const mjData*) const override {
    throw std::logic_error("controller plugin " + lib_.path() + ": compute() without a flight");
  }

  std::unique_ptr<ControllerFlight> startFlight() const override {
    tiltwing_controller_init init{};
    init.abi_version = TILTWING_CONTROLLER_ABI_VERSION;
    init.rate_hz = s_.rate_hz;
    init.plan = plan_;
    init.limits = limits_;
    init.setting_count = settings_.size();
    init.settings = settings_.empty() ? nullptr : settings_.data();
    char err[512] = {0};
    tiltwing_controller* h = api_.create(&init, err, sizeof(err));
    err[sizeof(err) - 1] = '\0';  // a plugin that forgot the terminator
    if (!h) {
      throw PluginError("controller plugin " + lib_.path() + ": tiltwing_controller_create failed: " +
                        (err[0] ? err : "no reason given"));
    }
    return std::make_unique<PluginFlight>(lib_.path(), api_, h, ref_, ix_);
  }

 private:
  SharedLibrary lib_;
  PluginApi api_;
  tiltwing_plan plan_{};
  tiltwing_limits limits_{};
  std::vector<tiltwing_setting> settings_;  // point into s_.plugin_settings
};

}  // namespace

std::unique_ptr<Controller> makePluginController(const ControllerContext& c) {
  return std::make_unique<PluginController>(c);
}

}  // namespace tiltwing
