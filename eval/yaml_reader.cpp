#include "eval/yaml_reader.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "common/decimal_number.h"
#include "common/text_file.h"

namespace tiltwing {

namespace {
std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ScenarioError(where(node_) + ": " + (path_.empty() ? "the document" : "key '" + path_ + "'") +
                        ": expected a mapping of keys");
  }
  // yaml-cpp keeps duplicate keys silently; a scenario must not
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) throw ScenarioError(where(kv.first) + ": duplicate key '" + keyPath(k.c_str()) + "'");
  }
}

std::string YamlMap::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1);
}

std::string YamlMap::keyPath(const char* key) const {
  if (!key) return path_;
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

const std::string& YamlMap::fileOf(const char* key) const {
  auto it = key ? origin_.find(key) : origin_.end();
  return it == origin_.end() ? file_ : it->second;
}

void YamlMap::fail(const char* key, const std::string& reason) const {
  const YAML::Node& c = node_;
  YAML::Node n = key && c[key] ? c[key] : c;
  const YAML::Mark m = n.Mark();
  const std::string& file = fileOf(key && c[key] ? key : nullptr);
  throw ScenarioError((m.line < 0 ? file : file + ":" + std::to_string(m.line + 1)) + ": key '" + keyPath(key) +
                      "': " + reason);
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.IsScalar() ? kv.first.Scalar() : std::string());
  return out;
}

bool YamlMap::has(const char* key) const {
  const YAML::Node& c = node_;
  return static_cast<bool>(c[key]);
}

bool YamlMap::isMap(const char* key) const {
  const YAML::Node& c = node_;
  return c[key] && c[key].IsMap();
}

std::vector<std::string> YamlMap::mergeIncludes(const char* key, const std::string& base_dir) {
  YAML::Node n = get(key);
  std::vector<std::string> paths;
  if (!n) return paths;
  std::vector<std::string> files;
  if (n.IsScalar()) {
    files.push_back(n.Scalar());
  } else if (n.IsSequence() && n.size() > 0) {
    for (const auto& e : n) {
      if (!e.IsScalar()) fail(key, "expected a file name or a list of file names");
      files.push_back(e.Scalar());
    }
  } else {
    fail(key, "expected a file name or a non-empty list of file names");
  }
  if (files.size() > kMaxIncludes) {
    fail(key, std::to_string(files.size()) + " included files; at most " + std::to_string(kMaxIncludes));
  }
  const std::string include_line = where(n);
  for (const std::string& name : files) {
    const std::string path = name.empty() || name[0] == '/' || base_dir.empty() ? name : base_dir + "/" + name;
    // a regular file only (/dev/zero or a FIFO would hang the reader), of a bounded size
    std::string text;
    const TextFileStatus st = readTextFile(path, kMaxYamlFileBytes, &text);
    if (st == TextFileStatus::Missing || st == TextFileStatus::ReadFailed) {
      fail(key, "cannot open included file '" + path + "'");
    }
    if (st != TextFileStatus::Ok) fail(key, "included file '" + path + "' " + describe(st, kMaxYamlFileBytes));
    const YAML::Node inc = parseYamlText(text, path);
    if (!inc || inc.IsNull()) fail(key, "included file '" + path + "' is empty");
    YamlMap checked(inc, path, "");  // a mapping without duplicate keys
    for (const auto& kv : inc) {
      const std::string k = kv.first.Scalar();
      const std::string at = path + ":" + std::to_string(kv.first.Mark().line + 1);
      if (k == key) throw ScenarioError(at + ": an included file cannot include others");
      if (!kv.second.IsMap()) {
        throw ScenarioError(at + ": key '" + k + "': an included file holds sections (mappings) only");
      }
      const YAML::Node& c = node_;
      if (c[k]) {
        const std::string other = fileOf(k.c_str()) + ":" + std::to_string(c[k].Mark().line + 1);
        throw ScenarioError(at + ": section '" + k + "' is also given in " + other + " (included from " +
                            include_line + "); give it once");
      }
      node_[k] = kv.second;
      origin_[k] = path;
    }
    paths.push_back(path);
  }
  return paths;
}

YAML::Node YamlMap::get(const char* key) {
  used_.insert(key);
  const YAML::Node& c = node_;  // const access never inserts
  YAML::Node n = c[key];
  if (n && n.IsNull()) fail(key, "has no value");
  return n;
}

double YamlMap::toNumber(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) throw ScenarioError(where(n) + ": key '" + key + "': expected a number");
  const std::string& s = n.Scalar();
  double v = 0;
  switch (parseDecimal(s, &v)) {
    case DecimalStatus::Ok:
      return v;
    case DecimalStatus::NonFinite:
      throw ScenarioError(where(n) + ": key '" + key + "': must be a finite number, got '" + s +
                          "' (NaN and infinity are not allowed)");
    case DecimalStatus::OutOfRange:
      throw ScenarioError(where(n) + ": key '" + key + "': the number '" + s + "' is out of the range of a double");
    case DecimalStatus::Syntax:
      break;
  }
  // YAML 1.2 would also read 0x1A, 0o17 or 1_000 as numbers; a scenario takes plain decimals only
  throw ScenarioError(where(n) + ": key '" + key + "': expected a number, got '" + s +
                      "' (plain decimals only, like 12, -0.5 or 1e-3)");
}

double YamlMap::number(const char* key, double def, double lo, double hi) {
  YAML::Node n = get(key);
  if (!n) return def;
  const double v = toNumber(n, keyPath(key));
  if (v < lo || v > hi) fail(key, "value " + fmt(v) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
  return v;
}

double YamlMap::requireNumber(const char* key, double lo, double hi) {
  if (!has(key)) fail(nullptr, "missing required key '" + keyPath(key) + "'");
  return number(key, 0, lo, hi);
}

long YamlMap::integer(const char* key, long def, long lo, long hi) {
  YAML::Node n = get(key);
  if (!n) return def;
  const double v = toNumber(n, keyPath(key));
  if (v != std::floor(v) || std::fabs(v) > 9e15) fail(key, "expected a whole number, got " + n.Scalar());
  if (v < lo || v > hi) {
    fail(key, "value " + n.Scalar() + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<long>(v);
}

bool YamlMap::boolean(const char* key, bool def) {
  YAML::Node n = get(key);
  if (!n) return def;
  if (!n.IsScalar()) fail(key, "expected true or false");
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "yes") return true;
  if (s == "false" || s == "False" || s == "no") return false;
  fail(key, "expected true or false, got '" + s + "'");
}

std::string YamlMap::string(const char* key, const std::string& def, std::initializer_list<const char*> options) {
  YAML::Node n = get(key);
  if (!n) return def;
  if (!n.IsScalar()) fail(key, "expected a string");
  const std::string s = n.Scalar();
  if (options.size() == 0) return s;
  std::string list;
  for (const char* o : options) {
    if (s == o) return s;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  fail(key, "unknown value '" + s + "' (expected one of: " + list + ")");
}

std::string YamlMap::requireString(const char* key, std::initializer_list<const char*> options) {
  if (!has(key)) fail(nullptr, "missing required key '" + keyPath(key) + "'");
  return string(key, "", options);
}

std::vector<double> YamlMap::numbers(const char* key, std::vector<double> def, size_t size, double lo, double hi) {
  YAML::Node n = get(key);
  if (!n) return def;
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  requireListLength(key, n);
  if (size ? n.size() != size : n.size() == 0) {
    fail(key, size ? "expected " + std::to_string(size) + " numbers, got " + std::to_string(n.size())
                   : std::string("expected a non-empty list"));
  }
  std::vector<double> out;
  for (const auto& e : n) {
    const double v = toNumber(e, keyPath(key));
    if (v < lo || v > hi) fail(key, "value " + fmt(v) + " is outside [" + fmt(lo) + ", " + fmt(hi) + "]");
    out.push_back(v);
  }
  return out;
}

std::vector<std::vector<double>> YamlMap::numberTable(const char* key, size_t size, double lo, double hi) {
  YAML::Node n = get(key);
  std::vector<std::vector<double>> out;
  if (!n) return out;
  if (!n.IsSequence() || n.size() == 0) fail(key, "expected a non-empty list of [" + std::to_string(size) + " numbers]");
  requireListLength(key, n);
  for (const auto& row : n) {
    if (!row.IsSequence() || row.size() != size) {
      throw ScenarioError(where(row) + ": key '" + keyPath(key) + "': each entry must be a list of " +
                          std::to_string(size) + " numbers");
    }
    std::vector<double> r;
    for (const auto& e : row) {
      const double v = toNumber(e, keyPath(key));
      if (v < lo || v > hi) {
        throw ScenarioError(where(e) + ": key '" + keyPath(key) + "': value " + fmt(v) + " is outside [" + fmt(lo) +
                            ", " + fmt(hi) + "]");
      }
      r.push_back(v);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<LocatedString> YamlMap::stringList(const char* key) {
  YAML::Node n = get(key);
  std::vector<LocatedString> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list");
  requireListLength(key, n);
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      throw ScenarioError(where(n[i]) + ": key '" + keyPath(key) + "[" + std::to_string(i) + "]': expected a string");
    }
    out.push_back({n[i].Scalar(), where(n[i])});
  }
  return out;
}

std::optional<YamlMap> YamlMap::map(const char* key) {
  YAML::Node n = get(key);
  if (!n) return std::nullopt;
  if (!n.IsMap()) fail(key, "expected a mapping of keys");
  return YamlMap(n, fileOf(key), keyPath(key));
}

YamlMap YamlMap::requireMap(const char* key) {
  if (!has(key)) fail(nullptr, "missing required section '" + keyPath(key) + "'");
  return *map(key);
}

std::vector<YamlMap> YamlMap::mapList(const char* key) {
  YAML::Node n = get(key);
  std::vector<YamlMap> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list");
  requireListLength(key, n);
  for (size_t i = 0; i < n.size(); ++i) {
    out.emplace_back(n[i], fileOf(key), keyPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_.count(k)) {
      throw ScenarioError(where(kv.first) + ": unknown key '" + keyPath(k.c_str()) + "'");
    }
  }
}

namespace {

// Counts nothing and keeps only where the last document started: the reader walks the documents with
// it to find how many there are, before yaml-cpp builds the first one.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark last;  // where the latest document's first token stands
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// What a token that no value can take is, for the message: the reason yaml-cpp stopped there.
std::string strayTokenReason(char c, int column) {
  const std::string col = " at column " + std::to_string(column);
  switch (c) {
    case ',':
      return "','" + col + " cannot follow the value before it; a comma separates entries only inside [...] or {...} "
             "(quote a value that starts with one)";
    case '?':
      return "an explicit key ('? ')" + col + " cannot follow the value before it; write 'key: value'";
    case '\'':
    case '"':
      return std::string("a quoted scalar (") + c + ")" + col +
             " cannot follow the value before it; outside [...] and {...} only ':' or a comment may follow a "
             "quoted scalar";
    default: {
      const unsigned char b = static_cast<unsigned char>(c);
      return (std::isprint(b) ? "'" + std::string(1, c) + "'" : "byte " + std::to_string(b)) + col +
             " cannot follow the value before it";
    }
  }
}

// Whether the document that yaml-cpp starts at `pos` opens as a YAML document does: at a '---', or after
// a line '...' that ended the document started at `previous`.
bool opensDocument(const std::string& text, int previous, int pos) {
  // a marker at a line's start, followed by a blank or the line's end, as yaml-cpp reads one
  auto marker = [&](size_t at, const char* m) {
    if ((at > 0 && text[at - 1] != '\n') || text.compare(at, 3, m) != 0) return false;
    return at + 3 >= text.size() || std::strchr(" \t\r\n", text[at + 3]) != nullptr;
  };
  if (pos < 0 || static_cast<size_t>(pos) > text.size()) return false;
  if (marker(static_cast<size_t>(pos), "---")) return true;
  for (size_t at = previous < 0 ? 0 : static_cast<size_t>(previous); at < static_cast<size_t>(pos); ++at) {
    if (marker(at, "...")) return true;
  }
  return false;
}

}  // namespace

YAML::Node parseYamlText(const std::string& text, const std::string& file) {
  // YAML's character set has no C0 control characters but tab, line feed and carriage return, and no DEL;
  // yaml-cpp 0.7 skips a NUL where a token starts, so "\0," would read as ","
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char b = static_cast<unsigned char>(text[i]);
    if (b == '\n') {
      ++line;
      line_start = i + 1;
    } else if ((b < 0x20 && b != '\t' && b != '\r') || b == 0x7f) {
      throw ScenarioError(file + ":" + std::to_string(line) + ": YAML syntax error: control character (byte " +
                          std::to_string(b) + ") at column " + std::to_string(i - line_start + 1) +
                          "; YAML allows only tab, line feed and carriage return");
    }
  }
  // yaml-cpp's LoadAll never returns when a token that no value can take follows the first value (a ','
  // after a scalar, a '? ' after a tagged root scalar, a quoted scalar after another): its document
  // loop emits an empty document at that token without consuming it, forever, and allocates until memory
  // runs out. So the documents are walked here first, with a handler that keeps nothing, and the walk
  // ends at the first document that does not open as YAML's documents do.
  int documents = 0;
  YAML::Mark second;  // where the second document starts
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    // yaml-cpp drops a UTF-8 byte-order mark before it counts positions
    const int bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    int previous = -1;  // position in `text` of the latest document's start
    while (parser.HandleNextDocument(starts)) {
      YAML::Mark m = starts.last;
      m.pos += bom;
      // a document after the first starts at '---' or after a '...'; yaml-cpp also begins one at any
      // token that the value before it cannot take ("'x' 'y'"), and at a stuck one over and over
      if (documents > 0 && (m.pos == previous || !opensDocument(text, previous, m.pos))) {
        const char c = m.pos >= 0 && m.pos < static_cast<int>(text.size()) ? text[static_cast<size_t>(m.pos)] : ' ';
        throw ScenarioError(file + ":" + std::to_string(m.line + 1) + ": YAML syntax error: " +
                            strayTokenReason(c, m.column + 1));
      }
      previous = m.pos;
      if (++documents == 2) second = m;
    }
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this one is "bad file"
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML nests too deeply (" + std::to_string(e.depth()) +
                        " levels of lists and mappings reached the parser's limit); a scenario needs a few");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (documents > 1) {
    throw ScenarioError(file + ":" + std::to_string(second.line + 1) + ": the file holds " + std::to_string(documents) +
                        " YAML documents (separated by '---'); a scenario is one document");
  }
  if (documents == 0) return YAML::Node();
  // the walk above parsed the same text without error, so this one returns
  return YAML::Load(text);
}

YAML::Node loadYamlFile(const std::string& file, const std::string& what) {
  std::string text;
  const TextFileStatus st = readTextFile(file, kMaxYamlFileBytes, &text);
  if (st != TextFileStatus::Ok) throw ScenarioError(file + ": " + what + " " + describe(st, kMaxYamlFileBytes));
  return parseYamlText(text, file);
}

void YamlMap::requireListLength(const char* key, const YAML::Node& list) const {
  if (list.size() > kMaxListLength) {
    fail(key, "a list of " + std::to_string(list.size()) + " entries; at most " + std::to_string(kMaxListLength) +
                  " are supported");
  }
}

}  // namespace tiltwing
