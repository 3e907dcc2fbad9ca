#include "app/output_paths.h"

#include <filesystem>
#include <system_error>

#include <unistd.h>

#include "app/cli.h"
#include "common/atomic_file.h"

namespace tiltwing {

namespace fs = std::filesystem;

namespace {

// a symbolic link whose target does not exist: writing through it would create a file elsewhere,
// and renaming onto it would replace the link; either surprises, so it is refused
void refuseDanglingLink(const std::string& path, const std::string& option) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(path, ec))) return;
  if (fs::exists(fs::status(path, ec))) return;
  const fs::path target = fs::read_symlink(path, ec);
  throw OutputError(path + ": " + option + " is a symbolic link to '" + target.string() +
                    "', which does not exist; give the real path");
}

// the path as the kernel would resolve it, for paths that may not exist yet
std::string resolved(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  if (ec) return path;
  const fs::path c = fs::weakly_canonical(abs, ec);
  return (ec ? abs : c).lexically_normal().string();
}

bool sameFile(const std::string& a, const std::string& b) {
  if (resolved(a) == resolved(b)) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec) && !ec;
}

// `dir` (existing or not) can hold new files: it, or its nearest existing ancestor, is a writable folder
void checkWritableFolder(const std::string& dir, const std::string& what) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  if (ec) throw OutputError(dir + ": " + what + ": " + ec.message());
  const bool exists = fs::exists(p, ec);
  while (!fs::exists(p, ec) && p.has_relative_path()) p = p.parent_path();
  const std::string prefix = dir + ": " + (exists ? what : "cannot create " + what);
  if (!fs::is_directory(p, ec)) throw OutputError(prefix + ": Not a directory ('" + p.string() + "' is a file)");
  if (::access(p.c_str(), W_OK) != 0) {
    throw OutputError(exists ? dir + ": " + what + " is not writable"
                             : prefix + ": its parent '" + p.string() + "' is not writable");
  }
}

}  // namespace

void checkOutputFolder(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw UsageError("option " + option + " needs a folder, got an empty string");
  refuseDanglingLink(dir, option);
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw OutputError(dir + ": " + option + " must be a folder, but this is an existing " +
                      (fs::is_regular_file(st) ? "file" : "non-folder (a device, a pipe or a socket)"));
  }
  checkWritableFolder(dir, "output folder");
}

void checkOutputFile(const std::string& file, const std::string& option) {
  if (file.empty()) throw UsageError("option " + option + " needs a file name, got an empty string");
  refuseDanglingLink(file, option);
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (fs::is_directory(st)) throw OutputError(file + ": " + option + " must be a file name, but this is a folder");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    throw OutputError(file + ": " + option + " must be a regular file, but this is a device, a pipe or a socket");
  }
  const fs::path parent = fs::path(file).parent_path();
  checkWritableFolder(parent.empty() ? "." : parent.string(), "output folder of " + option);
}

std::vector<NamedPath> scenarioInputs(const std::string& scenario_file, const std::vector<std::string>& includes,
                                      const std::string& model) {
  std::vector<NamedPath> in = {{scenario_file, "the scenario file"}, {model, "the scenario's model"}};
  for (const std::string& i : includes) in.push_back({i, "the scenario's include"});
  return in;
}

const std::vector<std::string>& runFolderFiles() {
  // the figures are render/figures.h's writeFigures()
  static const std::vector<std::string> files = {"plan.csv",
                                                 "sim.csv",
                                                 "transition.mp4",
                                                 "figures/fig3_time_histories.png",
                                                 "figures/fig4_path_thrust.png",
                                                 "figures/fig5_tube.png",
                                                 "figures/fig6_objective.png",
                                                 "figures/sim_vs_plan.png",
                                                 "report.html",
                                                 "summary.json"};
  return files;
}

void removeStaleOutputs(const std::string& dir, const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    const std::string f = (fs::path(dir) / n).string();
    std::error_code ec;
    fs::remove(f, ec);
    if (ec) throw OutputError(f + ": cannot remove the earlier run's file: " + ec.message());
  }
}

void refuseCollisions(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    for (const NamedPath& in : inputs) {
      if (sameFile(outputs[i].path, in.path)) {
        throw UsageError(outputs[i].role + " '" + outputs[i].path + "' is " + in.role + " '" + in.path +
                         "': refusing to overwrite an input; choose another output path");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (sameFile(outputs[i].path, outputs[j].path)) {
        throw UsageError(outputs[i].role + " '" + outputs[i].path + "' is the same file as " + outputs[j].role +
                         " '" + outputs[j].path + "': two outputs of one command cannot share a file");
      }
    }
  }
}

}  // namespace tiltwing
