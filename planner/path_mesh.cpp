#include "planner/path_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tiltwing {

std::vector<double> uniformMesh(double length, long steps) {
  std::vector<double> m(static_cast<size_t>(steps) + 1);
  for (long k = 0; k <= steps; ++k) m[k] = length * static_cast<double>(k) / static_cast<double>(steps);
  m.back() = length;
  return m;
}

std::vector<double> refineMesh(const std::vector<double>& mesh, const std::function<double(double)>& max_step,
                               long max_points) {
  std::vector<double> out;
  out.reserve(mesh.size());
  out.push_back(mesh.front());
  for (size_t j = 0; j + 1 < mesh.size(); ++j) {
    double s = mesh[j];
    const double end = mesh[j + 1];
    while (true) {
      const double d = max_step(s);
      if (!(d > 0)) throw std::invalid_argument("mesh grading: non-positive step at s = " + std::to_string(s));
      // finish the coarse step when the remainder fits, or is a sliver of the allowed step
      if (s + d >= end - 1e-3 * d) break;
      s += d;
      out.push_back(s);
      if (static_cast<long>(out.size()) > max_points) {
        throw std::length_error("the graded mesh needs more than mesh.max_points = " + std::to_string(max_points) +
                                " points (is the speed near zero over a long stretch?)");
      }
    }
    out.push_back(end);
  }
  return out;
}

}  // namespace tiltwing
