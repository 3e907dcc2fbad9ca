// The path mesh: uniform by default, graded where the speed is low (docs/paper-notes.md: low-speed stiffness).
#pragma once

#include <functional>
#include <vector>

namespace tiltwing {

/// N+1 equispaced arc lengths from 0 to length.
std::vector<double> uniformMesh(double length, long steps);

/// Refines `mesh` (keeping its points) so that each step is at most `max_step(s)`, evaluated at the
/// step's left end; throws std::length_error if that would exceed `max_points`.
std::vector<double> refineMesh(const std::vector<double>& mesh, const std::function<double(double)>& max_step,
                               long max_points);

}  // namespace tiltwing
