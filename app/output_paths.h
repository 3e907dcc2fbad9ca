// The output paths of a command, checked before any work: each one usable (not empty, not a
// dangling link, a folder where a folder is needed and a file where a file is), and none of them
// the same file as an input or as another output of the same command.
#pragma once

#include <string>
#include <vector>

namespace tiltwing {

/// A file a command reads or writes, with what it is for the messages ("the scenario", "--junit").
struct NamedPath {
  std::string path;
  std::string role;
};

/// Checks, creating nothing, that `dir` can be the output folder given by `option`: UsageError
/// (exit 2) if empty; OutputError (exit 5) for a file or a dangling symbolic link in its place, or a
/// folder that cannot be written (or created: a file in the way, an unwritable parent).
void checkOutputFolder(const std::string& dir, const std::string& option);

/// Checks, creating nothing, that `file` can be the output file given by `option`: UsageError if
/// empty; OutputError for a folder, a dangling symbolic link, a non-regular file (a device, a pipe)
/// or a folder it cannot be written into.
void checkOutputFile(const std::string& file, const std::string& option);

/// The scenario file, its includes and its model: the inputs every command reads.
std::vector<NamedPath> scenarioInputs(const std::string& scenario_file, const std::vector<std::string>& includes,
                                      const std::string& model);

/// The files `tiltwing run` writes in its output folder, relative to it; summary.json last.
const std::vector<std::string>& runFolderFiles();

/// Removes DIR/NAME for each name (a missing one is fine): an earlier run's files that must not
/// sit beside the new ones. Throws OutputError if one cannot be removed.
void removeStaleOutputs(const std::string& dir, const std::vector<std::string>& names);

/// Throws UsageError if an output is the same file as an input or as another output, after
/// resolving symbolic links (and hard links, for files that exist).
void refuseCollisions(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

}  // namespace tiltwing
