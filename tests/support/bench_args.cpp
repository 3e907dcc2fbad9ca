#include "tests/support/bench_args.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace tiltwing {

bool BenchArgs::parse(int argc, char** argv, const std::vector<std::string>& valued,
                      const std::vector<std::string>& flags, const std::string& usage) {
  scenario_ = std::string(TILTWING_SOURCE_DIR) + "/scenarios/paper_forward.yaml";
  values_.clear();
  auto known = [](const std::vector<std::string>& v, const std::string& a) {
    return std::find(v.begin(), v.end(), a) != v.end();
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0) {
      scenario_ = a;
    } else if (known(valued, a.substr(2)) && i + 1 < argc) {
      values_[a.substr(2)] = argv[++i];
    } else if (known(flags, a.substr(2))) {
      values_[a.substr(2)] = "";
    } else {
      std::fprintf(stderr, "usage: %s\n", usage.c_str());
      return false;
    }
  }
  return true;
}

long BenchArgs::number(const std::string& name, long fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : std::atol(it->second.c_str());
}

std::vector<long> BenchArgs::numbers(const std::string& name, const std::vector<long>& fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  std::vector<long> out;
  std::stringstream ss(it->second);
  for (std::string tok; std::getline(ss, tok, ',');) out.push_back(std::atol(tok.c_str()));
  return out;
}

}  // namespace tiltwing
