// plugin: a tracking controller in a shared library, loaded with dlopen() and called through the C
// interface of include/tiltwing/controller.h. The library is loaded once per design; each flight
// creates its own plugin handle (ControllerFlight), so a batch may fly many at once.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "sim/tracking_controller.h"

namespace tiltwing {

/// A plugin that cannot be loaded, lacks a symbol, has another ABI version, fails to create, returns
/// a non-zero status or a non-finite command. The message names the library, the symbol or field and
/// the reason.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A dlopen() handle, closed on destruction.
class SharedLibrary {
 public:
  /// Loads `path` (RTLD_NOW: every undefined symbol resolved now); throws PluginError on failure.
  explicit SharedLibrary(const std::string& path);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// The address of `name`; throws PluginError if the library does not export it.
  void* symbol(const char* name) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  void* handle_ = nullptr;
};

/// The most `controller.settings` entries a plugin gets.
constexpr size_t kMaxPluginSettings = 64;

}  // namespace tiltwing
