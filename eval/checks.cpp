#include "eval/checks.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "common/decimal_number.h"
#include "eval/yaml_reader.h"

namespace tiltwing {

namespace {

// the objects a metric may live in, in the order an unqualified name is looked up: the flown
// result first, since a gate is about what happened (max_alpha_e_deg is in both)
const char* const kGroups[] = {"tracking", "planner"};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

// the JSON value at a dotted path, or null if some part is missing
const nlohmann::json* lookup(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* j = &root;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!j->is_object()) return nullptr;
    auto it = j->find(part);
    if (it == j->end()) return nullptr;
    j = &*it;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return j;
}

// summaries write non-finite numbers as null (eval/summary.h), so null marks a number too
bool isMetric(const nlohmann::json& j) { return j.is_number() || j.is_null(); }

void collect(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>* out) {
  if (isMetric(j)) {
    out->push_back(prefix);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collect(it.value(), prefix + "." + it.key(), out);
  }
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    prev.swap(cur);
  }
  return prev[b.size()];
}

// the closest metric name, compared without the group prefix when the name has none
std::string suggestion(const std::string& name, const nlohmann::json& schema) {
  const bool qualified = name.find('.') != std::string::npos;
  std::string best;
  size_t best_d = std::string::npos;
  // in lookup order, so that a tie names the metric an unqualified name would resolve to
  std::vector<std::string> names;
  for (const char* g : kGroups) {
    auto it = schema.find(g);
    if (it != schema.end()) collect(*it, g, &names);
  }
  for (const std::string& m : names) {
    const std::string bare = m.substr(m.find('.') + 1);
    const std::string& other = qualified ? m : bare;
    // a name missing its unit suffix (max_alpha_e for max_alpha_e_deg) is as good as a typo
    const size_t d = other.compare(0, name.size(), name) == 0 ? 1 : editDistance(name, other);
    if (d < best_d) {
      best_d = d;
      best = m;
    }
  }
  return best_d <= std::max<size_t>(3, name.size() / 3) ? best : "";
}

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

struct Cursor {
  const std::string& s;
  size_t i = 0;
  void skipSpace() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool eat(const std::string& tok) {
    skipSpace();
    if (s.compare(i, tok.size(), tok) != 0) return false;
    i += tok.size();
    return true;
  }
  std::string name() {
    skipSpace();
    const size_t b = i;
    while (i < s.size() && isNameChar(s[i])) ++i;
    return s.substr(b, i - b);
  }
};

}  // namespace

std::vector<std::string> metricNames(const nlohmann::json& schema) {
  std::vector<std::string> out;
  for (const char* g : kGroups) {
    auto it = schema.find(g);
    if (it != schema.end()) collect(*it, g, &out);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Check parseCheck(const std::string& text, const std::string& where, const std::string& key,
                 const nlohmann::json& schema) {
  auto wrong = [&](const std::string& why) -> ScenarioError {
    return ScenarioError(where + ": key '" + key + "': check '" + text + "': " + why);
  };
  auto bad = [&](const std::string& why) -> ScenarioError {
    return wrong(why + " (expected METRIC OP NUMBER, e.g. 'max_alt_dev_m <= 5', with OP one of <=, <, >=, >; "
                       "abs(METRIC) for the magnitude)");
  };
  Check c;
  c.text = text;
  c.where = where;
  Cursor cur{text};
  // abs( is only a function call when the parenthesis follows: a metric may be called abs...
  cur.skipSpace();
  const size_t save = cur.i;
  if (cur.name() == "abs" && cur.eat("(")) {
    c.absolute = true;
  } else {
    cur.i = save;
  }
  const std::string name = cur.name();
  if (name.empty()) throw bad("no metric name");
  if (c.absolute && !cur.eat(")")) throw bad("missing ')' after abs(" + name);
  for (const char* op : {"<=", ">=", "<", ">"}) {
    if (cur.eat(op)) {
      c.op = op;
      break;
    }
  }
  if (c.op.empty()) {
    cur.skipSpace();
    throw bad(cur.i < text.size() ? "expected a comparison after '" + name + "', got '" + text.substr(cur.i) + "'"
                                  : "no comparison");
  }
  cur.skipSpace();
  std::string rest = text.substr(cur.i);
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.pop_back();
  // plain decimals, as every number a scenario holds (no 0x1A, no nan)
  if (parseDecimal(rest, &c.threshold) != DecimalStatus::Ok) {
    throw bad("the threshold '" + rest + "' is not a finite number");
  }

  // resolve the name: qualified as given, otherwise in each group in turn
  std::vector<std::string> candidates;
  const std::string head = name.substr(0, name.find('.'));
  if (head == "tracking" || head == "planner") {
    candidates.push_back(name);
  } else {
    for (const char* g : kGroups) candidates.push_back(std::string(g) + "." + name);
  }
  for (const std::string& path : candidates) {
    const nlohmann::json* j = lookup(schema, path);
    if (!j) continue;
    if (isMetric(*j)) {
      c.metric = path;
      return c;
    }
    if (j->is_object()) {
      std::vector<std::string> inside;
      collect(*j, path, &inside);
      std::string list;
      for (size_t i = 0; i < inside.size() && i < 6; ++i) list += (i ? ", " : "") + inside[i];
      throw wrong("'" + path + "' is a group, not a number; name one of its numbers: " + list);
    }
    throw wrong("'" + path + "' is not a number (it is " + std::string(j->type_name()) + ")");
  }
  const std::string near = suggestion(name, schema);
  throw wrong("unknown metric '" + name + "'" + (near.empty() ? "" : " (did you mean " + near + "?)") +
            "; the metrics are the numbers of summary.json's tracking and planner objects (docs/run.md)");
}

CheckResult evaluateCheck(const Check& c, const nlohmann::json& summary) {
  CheckResult r;
  r.check = c;
  const nlohmann::json* j = lookup(summary, c.metric);
  if (!j || !j->is_number()) {
    r.passed = false;
    r.message = !j ? "no value: summary.json has no " + c.metric : "no value (not finite)";
    return r;
  }
  double v = j->get<double>();
  if (c.absolute) v = std::fabs(v);
  r.value = v;
  const double t = c.threshold;
  r.passed = c.op == "<=" ? v <= t : c.op == "<" ? v < t : c.op == ">=" ? v >= t : v > t;
  // the negation of the comparison, as a reader would write it
  const char* broken = c.op == "<=" ? ">" : c.op == "<" ? ">=" : c.op == ">=" ? "<" : "<=";
  r.message = num(v) + " " + (r.passed ? c.op : broken) + " " + num(t);
  return r;
}

nlohmann::json checksSummary(const std::vector<Check>& checks, const std::vector<CheckResult>& results,
                             const std::string& not_evaluated_because) {
  nlohmann::json j;
  nlohmann::json list = nlohmann::json::array();
  int failed = 0;
  if (!not_evaluated_because.empty()) {
    j["verdict"] = checks.empty() ? "none" : "not_evaluated";
    j["reason"] = not_evaluated_because;
    for (const Check& c : checks) {
      list.push_back({{"check", c.text}, {"metric", c.metric}, {"source", c.where}, {"result", "not_evaluated"}});
    }
  } else {
    for (const CheckResult& r : results) {
      failed += !r.passed;
      nlohmann::json e = {{"check", r.check.text},
                          {"metric", r.check.metric},
                          {"abs", r.check.absolute},
                          {"op", r.check.op},
                          {"threshold", r.check.threshold},
                          {"value", r.value ? nlohmann::json(*r.value) : nlohmann::json()},
                          {"result", r.passed ? "pass" : "fail"},
                          {"message", r.message},
                          {"source", r.check.where}};
      list.push_back(std::move(e));
    }
    j["verdict"] = results.empty() ? "none" : failed ? "fail" : "pass";
  }
  j["total"] = checks.size();
  j["failed"] = failed;
  j["passed"] = not_evaluated_because.empty() ? static_cast<int>(results.size()) - failed : 0;
  j["results"] = std::move(list);
  return j;
}

void printCheckTable(const std::vector<CheckResult>& results, std::ostream& out) {
  if (results.empty()) {
    out << "checks: none in the scenario\n";
    return;
  }
  auto describe = [](const Check& c) {
    const std::string m = c.absolute ? "abs(" + c.metric + ")" : c.metric;
    return m + " " + c.op + " " + num(c.threshold);
  };
  size_t width = 5;
  for (const CheckResult& r : results) width = std::max(width, describe(r.check).size());
  char line[512];
  std::snprintf(line, sizeof(line), "  %-6s %-*s  %12s\n", "result", static_cast<int>(width), "check", "measured");
  out << "checks:\n" << line;
  int failed = 0;
  for (const CheckResult& r : results) {
    failed += !r.passed;
    const std::string value = r.value ? num(*r.value) : "n/a";
    std::snprintf(line, sizeof(line), "  %-6s %-*s  %12s", r.passed ? "PASS" : "FAIL", static_cast<int>(width),
                  describe(r.check).c_str(), value.c_str());
    out << line;
    if (!r.passed) out << "   (" << r.message << ", " << r.check.where << ")";
    out << "\n";
  }
  if (failed) {
    out << "verdict: FAIL (" << failed << " of " << results.size() << " checks failed)\n";
  } else {
    out << "verdict: PASS (all " << results.size() << " checks passed)\n";
  }
}

}  // namespace tiltwing
